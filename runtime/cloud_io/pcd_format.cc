#include "runtime/cloud_io/pcd_format.h"

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "runtime/cloud_io/cloud_text.h"
#include "runtime/cloud_io/lzf.h"
#include "runtime/cloud_io/scalar_type.h"
#include "runtime/common/error.h"

namespace kg {
namespace {

constexpr uint64_t kMaxPoints = std::numeric_limits<int>::max();

struct Field {
  std::string name;
  char letter = 'F';   // TYPE: F, I or U
  uint64_t size = 4;   // SIZE, bytes of one value
  uint64_t count = 1;  // COUNT, values
  ScalarType type = ScalarType::kFloat32;
  uint64_t offset = 0;         // bytes into one point of binary data
  uint64_t packed_offset = 0;  // the same without the '_' fields (binary_compressed)
  uint64_t word = 0;           // index of its first value on an ASCII line
};

struct Header {
  std::vector<Field> fields;
  uint64_t width = 0;
  uint64_t height = 0;
  uint64_t points = 0;
  PcdViewpoint viewpoint;
  PcdEncoding encoding = PcdEncoding::kAscii;
  size_t data_offset = 0;     // first byte after the DATA line
  size_t data_line = 0;       // number of the DATA line
  uint64_t point_bytes = 0;   // binary: bytes of one point
  uint64_t packed_bytes = 0;  // binary_compressed: the same without the '_' fields
  uint64_t words = 0;         // ASCII: values on one line
};

// The values of one header line (after its keyword) and its number (0: absent).
struct HeaderList {
  std::vector<std::string> words;
  size_t line = 0;
};

// The header lines that are checked together once all are read.
struct HeaderLines {
  HeaderList fields, sizes, types, counts;
  size_t width_line = 0;   // 0: absent
  size_t height_line = 0;  // 0: absent
  size_t points_line = 0;  // 0: absent
};

[[noreturn]] void Fail(const std::string& name, const std::string& what) {
  throw InputError(name + ": " + what);
}

[[noreturn]] void FailAt(const std::string& name, size_t line, const std::string& what) {
  Fail(name, "line " + std::to_string(line) + ": " + what);
}

ScalarType TypeOf(char letter, uint64_t size) {
  if (letter == 'F') return size == 4 ? ScalarType::kFloat32 : ScalarType::kFloat64;
  const bool is_signed = letter == 'I';
  switch (size) {
    case 1:
      return is_signed ? ScalarType::kInt8 : ScalarType::kUint8;
    case 2:
      return is_signed ? ScalarType::kInt16 : ScalarType::kUint16;
    case 4:
      return is_signed ? ScalarType::kInt32 : ScalarType::kUint32;
    default:
      return is_signed ? ScalarType::kInt64 : ScalarType::kUint64;
  }
}

// Reads the header lines up to DATA: the values into `h`, the FIELDS / SIZE
// / TYPE / COUNT lists and where things were into `lines_read`.
void ReadHeaderLines(std::string_view bytes, const std::string& name, Header* h,
                     HeaderLines* lines_read) {
  size_t version_line = 0, viewpoint_line = 0;
  LineCursor lines(bytes);
  std::string_view line;
  std::vector<std::string_view> words;
  while (lines.Next(&line)) {
    SplitWords(line, &words);
    if (words.empty() || words[0][0] == '#') continue;
    const size_t at = lines.line_number();
    const std::string key(words[0]);
    const auto once = [&](size_t* seen) {
      if (*seen != 0) FailAt(name, at, key + " repeats line " + std::to_string(*seen));
      *seen = at;
    };
    const auto one_value = [&]() {
      if (words.size() != 2) {
        FailAt(name, at, key + " takes one value, found " + std::to_string(words.size() - 1));
      }
      return words[1];
    };
    const auto count_value = [&](size_t* seen, uint64_t* value) {
      once(seen);
      if (!ParseUint(one_value(), value))
        FailAt(name, at, key + " " + Quoted(words[1]) + " is not a count");
    };
    const auto list = [&](HeaderList* out) {
      once(&out->line);
      out->words.assign(words.begin() + 1, words.end());
    };
    if (key == "VERSION") {
      once(&version_line);
      const std::string_view v = one_value();
      if (v != "0.7" && v != ".7" && v != "0.6" && v != ".6" && v != "0.5" && v != ".5") {
        FailAt(name, at, "VERSION " + Quoted(v) + " is not supported (expected 0.5, 0.6 or 0.7)");
      }
    } else if (key == "FIELDS" || key == "COLUMNS") {
      list(&lines_read->fields);
    } else if (key == "SIZE") {
      list(&lines_read->sizes);
    } else if (key == "TYPE") {
      list(&lines_read->types);
    } else if (key == "COUNT") {
      list(&lines_read->counts);
    } else if (key == "WIDTH") {
      count_value(&lines_read->width_line, &h->width);
    } else if (key == "HEIGHT") {
      count_value(&lines_read->height_line, &h->height);
    } else if (key == "POINTS") {
      count_value(&lines_read->points_line, &h->points);
    } else if (key == "VIEWPOINT") {
      once(&viewpoint_line);
      if (words.size() != 8) {
        FailAt(name, at,
               "VIEWPOINT takes 7 values (tx ty tz qw qx qy qz), found " +
                   std::to_string(words.size() - 1));
      }
      float v[7];
      for (int i = 0; i < 7; ++i) {
        if (!ParseFloat(words[i + 1], &v[i])) {
          FailAt(name, at, "VIEWPOINT value " + Quoted(words[i + 1]) + " is not a number");
        }
      }
      h->viewpoint.origin = Eigen::Vector3f(v[0], v[1], v[2]);
      h->viewpoint.orientation = Eigen::Quaternionf(v[3], v[4], v[5], v[6]);
    } else if (key == "DATA") {
      const std::string_view kind = one_value();
      if (kind == "ascii") {
        h->encoding = PcdEncoding::kAscii;
      } else if (kind == "binary") {
        h->encoding = PcdEncoding::kBinary;
      } else if (kind == "binary_compressed") {
        h->encoding = PcdEncoding::kBinaryCompressed;
      } else {
        FailAt(name, at, "DATA " + Quoted(kind) + " is not ascii, binary or binary_compressed");
      }
      h->data_offset = lines.offset();
      h->data_line = at;
      return;
    } else {
      FailAt(name, at, "unknown header line " + Quoted(line) + " (not a PCD file?)");
    }
  }
  Fail(name, "no DATA line: not a PCD file, or its header is cut short");
}

// Fills h->fields from the FIELDS / SIZE / TYPE / COUNT lists.
void ReadFields(const std::string& name, const HeaderLines& lines_read, Header* h) {
  const HeaderList& fields = lines_read.fields;
  const HeaderList& sizes = lines_read.sizes;
  const HeaderList& types = lines_read.types;
  const HeaderList& counts = lines_read.counts;
  if (fields.line == 0) Fail(name, "no FIELDS line in the header");
  const size_t n = fields.words.size();
  if (n == 0) FailAt(name, fields.line, "FIELDS names no field");
  const auto check_length = [&](const HeaderList& list, const char* key) {
    if (list.line == 0) Fail(name, std::string("no ") + key + " line in the header");
    if (list.words.size() != n) {
      FailAt(name, list.line,
             std::string(key) + " has " + std::to_string(list.words.size()) + " values for " +
                 std::to_string(n) + " FIELDS");
    }
  };
  check_length(sizes, "SIZE");
  check_length(types, "TYPE");
  if (counts.line != 0) check_length(counts, "COUNT");
  h->fields.resize(n);
  bool overflow = false;
  for (size_t i = 0; i < n; ++i) {
    Field& f = h->fields[i];
    f.name = fields.words[i];
    const std::string field = "field " + Quoted(f.name);
    if (!ParseUint(sizes.words[i], &f.size) ||
        (f.size != 1 && f.size != 2 && f.size != 4 && f.size != 8)) {
      FailAt(name, sizes.line,
             "SIZE of " + field + " is " + Quoted(sizes.words[i]) + ", expected 1, 2, 4 or 8");
    }
    const std::string& letter = types.words[i];
    if (letter != "F" && letter != "I" && letter != "U") {
      FailAt(name, types.line,
             "TYPE of " + field + " is " + Quoted(letter) + ", expected F, I or U");
    }
    f.letter = letter[0];
    if (f.letter == 'F' && f.size != 4 && f.size != 8) {
      FailAt(name, types.line,
             field + " is TYPE F of SIZE " + std::to_string(f.size) + " (F takes 4 or 8)");
    }
    f.type = TypeOf(f.letter, f.size);
    if (counts.line != 0 && (!ParseUint(counts.words[i], &f.count) || f.count == 0)) {
      FailAt(name, counts.line,
             "COUNT of " + field + " is " + Quoted(counts.words[i]) + ", expected 1 or more");
    }
    uint64_t bytes = 0;
    f.offset = h->point_bytes;
    f.packed_offset = h->packed_bytes;
    f.word = h->words;
    overflow |= __builtin_mul_overflow(f.size, f.count, &bytes);
    overflow |= __builtin_add_overflow(h->point_bytes, bytes, &h->point_bytes);
    if (f.name != "_") overflow |= __builtin_add_overflow(h->packed_bytes, bytes, &h->packed_bytes);
    overflow |= __builtin_add_overflow(h->words, f.count, &h->words);
  }
  if (overflow) Fail(name, "the SIZEs and COUNTs make one point larger than memory can hold");
}

// Checks WIDTH x HEIGHT against POINTS; fills them in as PCL does for old
// files without WIDTH / HEIGHT.
void ReadSize(const std::string& name, const HeaderLines& lines_read, Header* h) {
  const size_t points_line = lines_read.points_line;
  const size_t width_line = lines_read.width_line;
  const size_t height_line = lines_read.height_line;
  if (points_line == 0) Fail(name, "no POINTS line in the header");
  if (width_line == 0 && height_line == 0) {
    h->width = h->points;
    h->height = 1;
  } else if (width_line == 0) {
    FailAt(name, height_line, "HEIGHT without a WIDTH line");
  } else if (height_line == 0) {
    h->height = 1;
  }
  uint64_t product = 0;
  if (__builtin_mul_overflow(h->width, h->height, &product) || product != h->points) {
    FailAt(name, points_line,
           "POINTS " + std::to_string(h->points) + " is not WIDTH " + std::to_string(h->width) +
               " x HEIGHT " + std::to_string(h->height));
  }
  if (h->points == 0) FailAt(name, points_line, "POINTS is 0: the point cloud holds no points");
  if (h->points > kMaxPoints) {
    FailAt(name, points_line,
           "POINTS " + std::to_string(h->points) + " is more than a cloud holds (" +
               std::to_string(kMaxPoints) + ")");
  }
}

Header ReadHeader(std::string_view bytes, const std::string& name) {
  Header h;
  HeaderLines lines_read;
  ReadHeaderLines(bytes, name, &h, &lines_read);
  ReadFields(name, lines_read, &h);
  ReadSize(name, lines_read, &h);
  return h;
}

// Indices into h.fields of x, y, z, then normal_x, normal_y, normal_z when
// the file has all three.
std::vector<int> UsedFields(const Header& h, const std::string& name) {
  const auto find = [&](const char* wanted) {
    int found = -1;
    for (size_t i = 0; i < h.fields.size(); ++i) {
      if (h.fields[i].name != wanted) continue;
      if (found >= 0) Fail(name, std::string("field '") + wanted + "' appears twice in FIELDS");
      found = static_cast<int>(i);
    }
    return found;
  };
  std::vector<int> used;
  for (const char* axis : {"x", "y", "z"}) {
    used.push_back(find(axis));
    if (used.back() < 0) Fail(name, std::string("no '") + axis + "' field in the point cloud");
  }
  const int nx = find("normal_x"), ny = find("normal_y"), nz = find("normal_z");
  if (nx >= 0 && ny >= 0 && nz >= 0) used.insert(used.end(), {nx, ny, nz});
  for (int i : used) {
    const Field& f = h.fields[static_cast<size_t>(i)];
    if (f.letter != 'F' || f.count != 1) {
      Fail(name, "field " + Quoted(f.name) + " is TYPE " + f.letter + " SIZE " +
                     std::to_string(f.size) + " COUNT " + std::to_string(f.count) +
                     "; x, y, z and the normals must be F 4 or F 8 with COUNT 1");
    }
  }
  return used;
}

// A cloud of the header's size and layout, its values not yet set.
PointCloud Allocate(const Header& h, const std::vector<int>& used) {
  PointCloud out;
  const auto n = static_cast<Eigen::Index>(h.points);
  out.points.resize(3, n);
  if (used.size() == 6) out.normals.resize(3, n);
  out.width = static_cast<int>(h.width);
  out.height = static_cast<int>(h.height);
  return out;
}

// Copies the used fields of every point from binary values; value_at(f, i)
// points at field f of point i.
template <typename ValueAt>
void CopyBinary(const Header& h, const std::vector<int>& used, const ValueAt& value_at,
                PointCloud* out) {
  for (Eigen::Index i = 0; i < out->size(); ++i) {
    for (size_t k = 0; k < used.size(); ++k) {
      const int f = used[k];
      const float v = LoadFloat(value_at(f, i), h.fields[static_cast<size_t>(f)].type, true);
      (k < 3 ? out->points : out->normals)(static_cast<Eigen::Index>(k % 3), i) = v;
    }
  }
}

PointCloud DecodeAscii(std::string_view bytes, const Header& h, const std::vector<int>& used,
                       const std::string& name) {
  const uint64_t available = bytes.size() - h.data_offset;
  // A point is a line of h.words values, each at least a character and a separator.
  uint64_t min_line = 0;
  if (__builtin_mul_overflow(h.words, uint64_t{2}, &min_line) ||
      h.points > (available + 1) / min_line) {
    Fail(name, std::to_string(available) + " bytes of ASCII data cannot hold POINTS " +
                   std::to_string(h.points) + " of " + std::to_string(h.words) +
                   " values each: the file is cut short or POINTS is wrong");
  }
  PointCloud out = Allocate(h, used);
  LineCursor lines(bytes, h.data_offset, h.data_line + 1);
  std::string_view line;
  std::vector<std::string_view> words;
  Eigen::Index i = 0;
  while (lines.Next(&line)) {
    SplitWords(line, &words);
    if (words.empty()) continue;
    const size_t at = lines.line_number();
    if (i == out.size())
      FailAt(name, at, "more data lines than POINTS " + std::to_string(h.points));
    if (words.size() != h.words) {
      FailAt(name, at,
             std::to_string(words.size()) + " values, the FIELDS take " + std::to_string(h.words));
    }
    for (size_t k = 0; k < used.size(); ++k) {
      const Field& f = h.fields[static_cast<size_t>(used[k])];
      float& v = (k < 3 ? out.points : out.normals)(static_cast<Eigen::Index>(k % 3), i);
      if (!ParseFloat(words[f.word], &v)) {
        FailAt(name, at,
               "field " + Quoted(f.name) + ": " + Quoted(words[f.word]) + " is not a number");
      }
    }
    ++i;
  }
  if (i < out.size()) {
    Fail(name, "only " + std::to_string(i) + " of POINTS " + std::to_string(h.points) +
                   " data lines (the file is cut short?)");
  }
  return out;
}

PointCloud DecodeBinary(std::string_view bytes, const Header& h, const std::vector<int>& used,
                        const std::string& name) {
  const uint64_t available = bytes.size() - h.data_offset;
  if (h.points > available / h.point_bytes) {
    Fail(name, std::to_string(available) + " bytes of binary data, POINTS " +
                   std::to_string(h.points) + " of " + std::to_string(h.point_bytes) +
                   " bytes need more: the file is cut short or POINTS is wrong");
  }
  PointCloud out = Allocate(h, used);
  const char* data = bytes.data() + h.data_offset;
  CopyBinary(
      h, used,
      [&](int f, Eigen::Index i) {
        return data + static_cast<uint64_t>(i) * h.point_bytes +
               h.fields[static_cast<size_t>(f)].offset;
      },
      &out);
  return out;
}

PointCloud DecodeCompressed(std::string_view bytes, const Header& h, const std::vector<int>& used,
                            const std::string& name) {
  const uint64_t available = bytes.size() - h.data_offset;
  if (available < 8)
    Fail(name, "binary_compressed data without its two sizes (the file is cut short)");
  const char* data = bytes.data() + h.data_offset;
  const uint64_t compressed = LoadRaw<uint32_t>(data, true);
  const uint64_t raw = LoadRaw<uint32_t>(data + 4, true);
  if (compressed > available - 8) {
    Fail(name, "binary_compressed data of " + std::to_string(compressed) +
                   " bytes, the file holds " + std::to_string(available - 8) +
                   " after the sizes (cut short?)");
  }
  uint64_t expected = 0;
  if (__builtin_mul_overflow(h.points, h.packed_bytes, &expected) || raw != expected) {
    Fail(name, "binary_compressed data decompresses to " + std::to_string(raw) +
                   " bytes, the header needs " + std::to_string(h.points) + " points of " +
                   std::to_string(h.packed_bytes) + " bytes");
  }
  if (raw > compressed * kLzfMaxExpansion) {
    Fail(name, std::to_string(compressed) +
                   " bytes of binary_compressed data cannot decompress to " + std::to_string(raw) +
                   " (corrupt sizes)");
  }
  std::unique_ptr<char[]> columns(new char[raw]);
  std::string why;
  if (!LzfDecompress(std::string_view(data + 8, compressed), columns.get(), raw, &why)) {
    Fail(name, "binary_compressed data is corrupt: " + why);
  }
  PointCloud out = Allocate(h, used);
  CopyBinary(
      h, used,
      [&](int f, Eigen::Index i) {
        const Field& field = h.fields[static_cast<size_t>(f)];
        return columns.get() + field.packed_offset * h.points +
               static_cast<uint64_t>(i) * field.size;
      },
      &out);
  return out;
}

}  // namespace

PointCloud DecodePcd(std::string_view bytes, const std::string& name, PcdViewpoint* viewpoint) {
  const Header h = ReadHeader(bytes, name);
  const std::vector<int> used = UsedFields(h, name);
  *viewpoint = h.viewpoint;
  switch (h.encoding) {
    case PcdEncoding::kAscii:
      return DecodeAscii(bytes, h, used, name);
    case PcdEncoding::kBinary:
      return DecodeBinary(bytes, h, used, name);
    case PcdEncoding::kBinaryCompressed:
      return DecodeCompressed(bytes, h, used, name);
  }
  return {};
}

std::string EncodePcd(const PointCloud& cloud, float scale, PcdEncoding encoding,
                      const PcdViewpoint& viewpoint, const std::string& name) {
  const Eigen::Index n = cloud.size();
  const int fields = cloud.has_normals() ? 6 : 3;
  std::string out = "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z";
  if (fields == 6) out += " normal_x normal_y normal_z";
  const auto repeat = [&](const char* key, const char* value) {
    out += key;
    for (int f = 0; f < fields; ++f) out += value;
  };
  repeat("\nSIZE", " 4");
  repeat("\nTYPE", " F");
  repeat("\nCOUNT", " 1");
  out += "\nWIDTH " + std::to_string(cloud.organised() ? cloud.width : n);
  out += "\nHEIGHT " + std::to_string(cloud.organised() ? cloud.height : 1);
  out += "\nVIEWPOINT";
  const Eigen::Quaternionf& q = viewpoint.orientation;
  for (float v : {viewpoint.origin.x(), viewpoint.origin.y(), viewpoint.origin.z(), q.w(), q.x(),
                  q.y(), q.z()}) {
    out += ' ';
    AppendFloat(v, &out);
  }
  out += "\nPOINTS " + std::to_string(n) + "\nDATA ";
  const auto value = [&](int f, Eigen::Index i) {
    return f < 3 ? cloud.points(f, i) * scale : cloud.normals(f - 3, i);
  };
  switch (encoding) {
    case PcdEncoding::kAscii:
      out += "ascii\n";
      out.reserve(out.size() + static_cast<size_t>(n * fields * 12));
      for (Eigen::Index i = 0; i < n; ++i) {
        for (int f = 0; f < fields; ++f) {
          if (f > 0) out += ' ';
          AppendFloat(value(f, i), &out);
        }
        out += '\n';
      }
      break;
    case PcdEncoding::kBinary:
      out += "binary\n";
      out.reserve(out.size() + static_cast<size_t>(n * fields) * sizeof(float));
      for (Eigen::Index i = 0; i < n; ++i) {
        for (int f = 0; f < fields; ++f) StoreRaw(value(f, i), true, &out);
      }
      break;
    case PcdEncoding::kBinaryCompressed: {
      out += "binary_compressed\n";
      std::string columns;
      columns.reserve(static_cast<size_t>(n * fields) * sizeof(float));
      for (int f = 0; f < fields; ++f) {
        for (Eigen::Index i = 0; i < n; ++i) StoreRaw(value(f, i), true, &columns);
      }
      const std::string packed = LzfCompress(columns);
      if (columns.size() > std::numeric_limits<uint32_t>::max() ||
          packed.size() > std::numeric_limits<uint32_t>::max()) {
        throw InputError(name + ": " + std::to_string(columns.size()) +
                         " bytes of points are too many for binary_compressed (at most 4 GiB)");
      }
      StoreRaw(static_cast<uint32_t>(packed.size()), true, &out);
      StoreRaw(static_cast<uint32_t>(columns.size()), true, &out);
      out += packed;
      break;
    }
  }
  return out;
}

}  // namespace kg

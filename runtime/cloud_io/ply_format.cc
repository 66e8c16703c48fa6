#include "runtime/cloud_io/ply_format.h"

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "runtime/cloud_io/cloud_text.h"
#include "runtime/cloud_io/scalar_type.h"
#include "runtime/common/error.h"

namespace kg {
namespace {

constexpr uint64_t kMaxPoints = std::numeric_limits<int>::max();

struct Property {
  std::string name;
  ScalarType type = ScalarType::kFloat32;  // the value, or each item of a list
  bool list = false;
  ScalarType count_type = ScalarType::kUint8;  // lists: the type of the length
};

struct Element {
  std::string name;
  uint64_t count = 0;
  std::vector<Property> properties;
  size_t line = 0;  // of its "element" line
};

struct Header {
  PlyEncoding encoding = PlyEncoding::kAscii;
  std::vector<Element> elements;
  uint64_t num_cols = 0;   // obj_info num_cols, 0 when absent
  uint64_t num_rows = 0;   // obj_info num_rows, 0 when absent
  size_t data_offset = 0;  // first byte after end_header
  size_t data_line = 0;    // number of the end_header line
};

// What the cloud reads from the elements.
struct Layout {
  size_t vertex = 0;         // index of the vertex element
  int grid = -1;             // index of the range_grid element, or -1
  int camera = -1;           // index of a camera element with a viewport, or -1
  size_t viewport[2] = {};   // its viewportx and viewporty properties
  std::vector<size_t> used;  // vertex properties x y z [nx ny nz]
};

// What the data says beyond the vertices.
struct Extras {
  std::vector<int64_t> grid;       // first vertex index of each range_grid entry, -1 when empty
  int64_t viewport[2] = {-1, -1};  // the first camera's viewportx, viewporty (-1: none)
};

[[noreturn]] void Fail(const std::string& name, const std::string& what) {
  throw InputError(name + ": " + what);
}

[[noreturn]] void FailAt(const std::string& name, size_t line, const std::string& what) {
  Fail(name, "line " + std::to_string(line) + ": " + what);
}

std::optional<ScalarType> TypeNamed(std::string_view s) {
  if (s == "char" || s == "int8") return ScalarType::kInt8;
  if (s == "uchar" || s == "uint8") return ScalarType::kUint8;
  if (s == "short" || s == "int16") return ScalarType::kInt16;
  if (s == "ushort" || s == "uint16") return ScalarType::kUint16;
  if (s == "int" || s == "int32") return ScalarType::kInt32;
  if (s == "uint" || s == "uint32") return ScalarType::kUint32;
  if (s == "float" || s == "float32") return ScalarType::kFloat32;
  if (s == "double" || s == "float64") return ScalarType::kFloat64;
  return std::nullopt;
}

// Adds the property declared by `words` ("property" ...) to `e`.
void ReadProperty(const std::vector<std::string_view>& words, const std::string& name, size_t at,
                  Element* e) {
  Property p;
  const auto type = [&](std::string_view word) {
    const std::optional<ScalarType> t = TypeNamed(word);
    if (!t) FailAt(name, at, "unknown property type " + Quoted(word));
    return *t;
  };
  if (words.size() == 5 && words[1] == "list") {
    p.list = true;
    p.count_type = type(words[2]);
    p.type = type(words[3]);
    p.name = words[4];
    if (IsFloatingPoint(p.count_type)) {
      FailAt(name, at, "list " + Quoted(p.name) + " has a floating-point length type");
    }
  } else if (words.size() == 3 && words[1] != "list") {
    p.type = type(words[1]);
    p.name = words[2];
  } else {
    FailAt(name, at, "property takes a type and a name, or list, two types and a name");
  }
  for (const Property& other : e->properties) {
    if (other.name == p.name) {
      FailAt(name, at, "element " + Quoted(e->name) + " has two properties " + Quoted(p.name));
    }
  }
  e->properties.push_back(p);
}

Header ReadHeader(std::string_view bytes, const std::string& name) {
  Header h;
  LineCursor lines(bytes);
  std::string_view line;
  std::vector<std::string_view> words;
  if (lines.Next(&line)) SplitWords(line, &words);
  if (words.size() != 1 || words[0] != "ply")
    Fail(name, "not a PLY file (the first line is not 'ply')");
  bool have_format = false;
  while (lines.Next(&line)) {
    SplitWords(line, &words);
    if (words.empty()) continue;
    const size_t at = lines.line_number();
    const std::string_view key = words[0];
    if (key == "format") {
      if (have_format) FailAt(name, at, "a second format line");
      if (words.size() != 3) FailAt(name, at, "format takes an encoding and a version");
      if (words[1] == "ascii") {
        h.encoding = PlyEncoding::kAscii;
      } else if (words[1] == "binary_little_endian") {
        h.encoding = PlyEncoding::kBinaryLittleEndian;
      } else if (words[1] == "binary_big_endian") {
        h.encoding = PlyEncoding::kBinaryBigEndian;
      } else {
        FailAt(name, at,
               "format " + Quoted(words[1]) +
                   " is not ascii, binary_little_endian or binary_big_endian");
      }
      if (words[2] != "1.0") FailAt(name, at, "format version " + Quoted(words[2]) + " is not 1.0");
      have_format = true;
    } else if (key == "comment") {
      continue;
    } else if (key == "obj_info") {
      if (words.size() < 2 || (words[1] != "num_cols" && words[1] != "num_rows")) continue;
      uint64_t value = 0;
      if (words.size() != 3 || !ParseUint(words[2], &value)) {
        FailAt(name, at, "obj_info " + std::string(words[1]) + " takes one count");
      }
      (words[1] == "num_cols" ? h.num_cols : h.num_rows) = value;
    } else if (key == "element") {
      Element e;
      if (words.size() != 3) FailAt(name, at, "element takes a name and a count");
      e.name = words[1];
      e.line = at;
      if (!ParseUint(words[2], &e.count)) {
        FailAt(name, at,
               "element " + Quoted(e.name) + " count " + Quoted(words[2]) + " is not a count");
      }
      for (const Element& other : h.elements) {
        if (other.name == e.name && (e.name == "vertex" || e.name == "range_grid")) {
          FailAt(
              name, at,
              "a second " + Quoted(e.name) + " element (line " + std::to_string(other.line) + ")");
        }
      }
      h.elements.push_back(e);
    } else if (key == "property") {
      if (h.elements.empty()) FailAt(name, at, "property before any element");
      ReadProperty(words, name, at, &h.elements.back());
    } else if (key == "end_header") {
      if (!have_format) Fail(name, "no format line in the header");
      h.data_offset = lines.offset();
      h.data_line = at;
      return h;
    } else {
      FailAt(name, at, "unknown header line " + Quoted(line));
    }
  }
  Fail(name, "no end_header line: not a PLY file, or its header is cut short");
}

// Where the cloud's values are; checks the header against the file's size.
Layout Plan(const Header& h, size_t data_bytes, const std::string& name) {
  Layout layout;
  bool have_vertex = false;
  for (size_t e = 0; e < h.elements.size(); ++e) {
    const Element& el = h.elements[e];
    if (el.count > 0 && el.properties.empty()) {
      FailAt(name, el.line, "element " + Quoted(el.name) + " has no properties");
    }
    if (el.name == "vertex") {
      layout.vertex = e;
      have_vertex = true;
    }
    if (el.name == "range_grid") {
      if (el.properties.size() != 1 || !el.properties[0].list ||
          IsFloatingPoint(el.properties[0].type)) {
        FailAt(name, el.line, "element range_grid must hold one list of integer vertex indices");
      }
      layout.grid = static_cast<int>(e);
    }
    if (el.name == "camera" && el.count > 0) {
      // PCL's writer (use_camera) gives the organised size as the viewport.
      int found = 0;
      for (size_t p = 0; p < el.properties.size(); ++p) {
        const Property& prop = el.properties[p];
        const int axis = prop.name == "viewportx" ? 0 : prop.name == "viewporty" ? 1 : -1;
        if (axis < 0 || prop.list || IsFloatingPoint(prop.type)) continue;
        layout.viewport[axis] = p;
        found |= 1 << axis;
      }
      if (found == 3) layout.camera = static_cast<int>(e);
    }
    if ((el.name == "vertex" || el.name == "range_grid") && el.count > kMaxPoints) {
      FailAt(name, el.line,
             "element " + el.name + " " + std::to_string(el.count) +
                 " is more than a cloud holds (" + std::to_string(kMaxPoints) + ")");
    }
  }
  if (!have_vertex) Fail(name, "no vertex element in the header");
  const Element& vertex = h.elements[layout.vertex];
  const auto find = [&](const char* wanted) {
    for (size_t p = 0; p < vertex.properties.size(); ++p) {
      if (vertex.properties[p].name == wanted) return static_cast<int>(p);
    }
    return -1;
  };
  for (const char* axis : {"x", "y", "z"}) {
    const int p = find(axis);
    if (p < 0) Fail(name, std::string("no '") + axis + "' property in the vertex element");
    layout.used.push_back(static_cast<size_t>(p));
  }
  for (const auto& names : {std::array<const char*, 3>{"nx", "ny", "nz"},
                            std::array<const char*, 3>{"normal_x", "normal_y", "normal_z"}}) {
    const int nx = find(names[0]), ny = find(names[1]), nz = find(names[2]);
    if (layout.used.size() == 3 && nx >= 0 && ny >= 0 && nz >= 0) {
      layout.used.insert(layout.used.end(), {static_cast<size_t>(nx), static_cast<size_t>(ny),
                                             static_cast<size_t>(nz)});
    }
  }
  for (size_t p : layout.used) {
    const Property& prop = vertex.properties[p];
    if (prop.list || !IsFloatingPoint(prop.type)) {
      Fail(name, "vertex property " + Quoted(prop.name) + " is " +
                     (prop.list ? "a list" : "an integer") +
                     "; x, y, z and the normals must be float or double");
    }
  }
  const uint64_t cols = h.num_cols, rows = h.num_rows;
  if (cols > 0 && rows > 0 && (layout.grid >= 0 || layout.camera < 0)) {
    const uint64_t cells =
        layout.grid >= 0 ? h.elements[static_cast<size_t>(layout.grid)].count : vertex.count;
    uint64_t product = 0;
    if (__builtin_mul_overflow(cols, rows, &product) || product != cells) {
      Fail(name,
           "obj_info num_cols " + std::to_string(cols) + " x num_rows " + std::to_string(rows) +
               (layout.grid >= 0 ? " is not the " + std::to_string(cells) + " range_grid entries"
                                 : " is not the " + std::to_string(cells) +
                                       " vertices (and there is no range_grid)"));
    }
  }
  // Every value takes at least its bytes (binary) or a character and a
  // separator (ASCII): a header claiming more than the file holds is caught
  // before anything is allocated.
  const bool ascii = h.encoding == PlyEncoding::kAscii;
  uint64_t need = 0;
  bool overflow = false;
  std::string counts;
  for (const Element& el : h.elements) {
    uint64_t per = 0;
    for (const Property& p : el.properties) {
      per += ascii ? 2 : static_cast<uint64_t>(SizeOf(p.list ? p.count_type : p.type));
    }
    uint64_t bytes = 0;
    overflow |= __builtin_mul_overflow(el.count, per, &bytes);
    overflow |= __builtin_add_overflow(need, bytes, &need);
    counts += (counts.empty() ? "" : ", ") + el.name + " " + std::to_string(el.count);
  }
  if (overflow || need > data_bytes + (ascii ? 1 : 0)) {
    Fail(name, "the elements (" + counts + ") need " +
                   (overflow ? "more than 2^64" : "at least " + std::to_string(need)) +
                   " bytes, the file holds " + std::to_string(data_bytes) +
                   " after the header: it is cut short or a count is wrong");
  }
  return layout;
}

// Reads every element into `vertices` (allocated) and `extras`.
void ReadBinary(std::string_view bytes, const Header& h, const Layout& layout,
                const std::string& name, PointCloud* vertices, Extras* extras) {
  const bool little = h.encoding == PlyEncoding::kBinaryLittleEndian;
  const char* p = bytes.data() + h.data_offset;
  const char* const end = bytes.data() + bytes.size();
  for (size_t e = 0; e < h.elements.size(); ++e) {
    const Element& el = h.elements[e];
    const bool is_vertex = e == layout.vertex;
    const bool is_grid = static_cast<int>(e) == layout.grid;
    const bool is_camera = static_cast<int>(e) == layout.camera;
    std::vector<const char*> at(el.properties.size(), nullptr);
    for (uint64_t k = 0; k < el.count; ++k) {
      const auto where = [&]() {
        return "element " + Quoted(el.name) + " " + std::to_string(k) + " of " +
               std::to_string(el.count);
      };
      const auto need = [&](uint64_t n) {
        if (static_cast<uint64_t>(end - p) < n) {
          Fail(name, "the binary data ends inside " + where() + " (the file is cut short)");
        }
      };
      for (size_t q = 0; q < el.properties.size(); ++q) {
        const Property& prop = el.properties[q];
        if (!prop.list) {
          need(static_cast<uint64_t>(SizeOf(prop.type)));
          at[q] = p;
          p += SizeOf(prop.type);
          continue;
        }
        need(static_cast<uint64_t>(SizeOf(prop.count_type)));
        const double length = LoadAsDouble(p, prop.count_type, little);
        p += SizeOf(prop.count_type);
        if (length < 0)
          Fail(name, where() + ": list " + Quoted(prop.name) + " has a negative length");
        const auto items = static_cast<uint64_t>(length);
        const auto item_size = static_cast<uint64_t>(SizeOf(prop.type));
        if (items > static_cast<uint64_t>(end - p) / item_size) {
          Fail(name, "the binary data ends inside " + where() + " (the file is cut short)");
        }
        if (is_grid) {
          const double index = items == 0 ? -1 : LoadAsDouble(p, prop.type, little);
          if (items > 0 && index < 0)
            Fail(name, where() + ": vertex index " + std::to_string(index));
          extras->grid.push_back(static_cast<int64_t>(index));
        }
        p += items * item_size;
      }
      if (is_camera && k == 0) {
        for (int a = 0; a < 2; ++a) {
          const size_t q = layout.viewport[a];
          extras->viewport[a] =
              static_cast<int64_t>(LoadAsDouble(at[q], el.properties[q].type, little));
        }
      }
      if (!is_vertex) continue;
      for (size_t j = 0; j < layout.used.size(); ++j) {
        const float v = LoadFloat(at[layout.used[j]], el.properties[layout.used[j]].type, little);
        (j < 3 ? vertices->points : vertices->normals)(static_cast<Eigen::Index>(j % 3),
                                                       static_cast<Eigen::Index>(k)) = v;
      }
    }
  }
}

void ReadAscii(std::string_view bytes, const Header& h, const Layout& layout,
               const std::string& name, PointCloud* vertices, Extras* extras) {
  LineCursor lines(bytes, h.data_offset, h.data_line + 1);
  std::string_view line;
  std::vector<std::string_view> words;
  for (size_t e = 0; e < h.elements.size(); ++e) {
    const Element& el = h.elements[e];
    const bool is_vertex = e == layout.vertex;
    const bool is_grid = static_cast<int>(e) == layout.grid;
    const bool is_camera = static_cast<int>(e) == layout.camera;
    std::vector<size_t> at(el.properties.size(), 0);
    for (uint64_t k = 0; k < el.count; ++k) {
      const auto where = [&]() {
        return "element " + Quoted(el.name) + " " + std::to_string(k) + " of " +
               std::to_string(el.count);
      };
      do {
        if (!lines.Next(&line))
          Fail(name, "the data ends before " + where() + " (the file is cut short)");
        SplitWords(line, &words);
      } while (words.empty());
      const size_t line_at = lines.line_number();
      size_t w = 0;
      for (size_t q = 0; q < el.properties.size(); ++q) {
        const Property& prop = el.properties[q];
        if (w >= words.size()) {
          FailAt(name, line_at,
                 where() + " has " + std::to_string(words.size()) + " values, too few");
        }
        at[q] = w++;
        if (!prop.list) continue;
        uint64_t items = 0;
        if (!ParseUint(words[at[q]], &items)) {
          FailAt(name, line_at,
                 where() + ": list " + Quoted(prop.name) + " length " + Quoted(words[at[q]]) +
                     " is not a count");
        }
        if (items > words.size() - w) {
          FailAt(name, line_at,
                 where() + ": list " + Quoted(prop.name) + " of " + std::to_string(items) +
                     " items, the line has " + std::to_string(words.size() - w) + " more values");
        }
        if (is_grid) {
          int64_t index = -1;
          if (items > 0 && (!ParseInt(words[w], &index) || index < 0)) {
            FailAt(name, line_at, where() + ": " + Quoted(words[w]) + " is not a vertex index");
          }
          extras->grid.push_back(index);
        }
        w += items;
      }
      if (w != words.size()) {
        FailAt(name, line_at,
               where() + " has " + std::to_string(words.size()) + " values, its properties take " +
                   std::to_string(w));
      }
      if (is_camera && k == 0) {
        for (int a = 0; a < 2; ++a) {
          const std::string_view word = words[at[layout.viewport[a]]];
          if (!ParseInt(word, &extras->viewport[a])) {
            FailAt(name, line_at,
                   "camera " + el.properties[layout.viewport[a]].name + " " + Quoted(word) +
                       " is not an integer");
          }
        }
      }
      if (!is_vertex) continue;
      for (size_t j = 0; j < layout.used.size(); ++j) {
        const std::string_view word = words[at[layout.used[j]]];
        float& v = (j < 3 ? vertices->points : vertices->normals)(static_cast<Eigen::Index>(j % 3),
                                                                  static_cast<Eigen::Index>(k));
        if (!ParseFloat(word, &v)) {
          FailAt(name, line_at,
                 "property " + Quoted(el.properties[layout.used[j]].name) + ": " + Quoted(word) +
                     " is not a number");
        }
      }
    }
  }
  while (lines.Next(&line)) {
    SplitWords(line, &words);
    if (!words.empty())
      FailAt(name, lines.line_number(), "data after the last element (wrong element counts?)");
  }
}

// Lays the vertices out as the file says: through the range_grid when there
// is one (num_cols x num_rows of it), else as the camera viewport, else
// num_cols x num_rows, else one row.
PointCloud Organise(const Header& h, const Layout& layout, PointCloud vertices,
                    const Extras& extras, const std::string& name) {
  const int64_t cols = static_cast<int64_t>(h.num_cols), rows = static_cast<int64_t>(h.num_rows);
  const bool have_obj_info = cols > 0 && rows > 0;
  if (layout.grid < 0) {
    const int64_t n = vertices.size();
    if (n == 0) Fail(name, "element vertex 0: the point cloud holds no points");
    int64_t width = have_obj_info ? cols : n, height = have_obj_info ? rows : 1;
    if (layout.camera >= 0) {
      width = extras.viewport[0];
      height = extras.viewport[1];
      int64_t product = 0;
      if (width < 0 || height < 0 || __builtin_mul_overflow(width, height, &product) ||
          product != n) {
        Fail(name, "camera viewportx " + std::to_string(width) + " x viewporty " +
                       std::to_string(height) + " is not the " + std::to_string(n) + " vertices");
      }
    }
    vertices.width = static_cast<int>(width);
    vertices.height = static_cast<int>(height);
    return vertices;
  }
  const auto n = static_cast<Eigen::Index>(extras.grid.size());
  if (n == 0) Fail(name, "element range_grid 0: the point cloud holds no points");
  PointCloud out;
  out.points.setConstant(3, n, std::numeric_limits<float>::quiet_NaN());
  const bool normals = layout.used.size() == 6;
  if (normals) out.normals.setConstant(3, n, std::numeric_limits<float>::quiet_NaN());
  for (Eigen::Index r = 0; r < n; ++r) {
    const int64_t v = extras.grid[static_cast<size_t>(r)];
    if (v < 0) continue;
    if (v >= vertices.size()) {
      Fail(name, "range_grid entry " + std::to_string(r) + " refers to vertex " +
                     std::to_string(v) + " of " + std::to_string(vertices.size()));
    }
    out.points.col(r) = vertices.points.col(v);
    if (normals) out.normals.col(r) = vertices.normals.col(v);
  }
  out.width = static_cast<int>(have_obj_info ? cols : n);
  out.height = static_cast<int>(have_obj_info ? rows : 1);
  return out;
}

}  // namespace

PointCloud DecodePly(std::string_view bytes, const std::string& name) {
  const Header h = ReadHeader(bytes, name);
  const Layout layout = Plan(h, bytes.size() - h.data_offset, name);
  const auto n = static_cast<Eigen::Index>(h.elements[layout.vertex].count);
  PointCloud vertices;
  vertices.points.resize(3, n);
  if (layout.used.size() == 6) vertices.normals.resize(3, n);
  Extras extras;
  if (layout.grid >= 0) extras.grid.reserve(h.elements[static_cast<size_t>(layout.grid)].count);
  if (h.encoding == PlyEncoding::kAscii) {
    ReadAscii(bytes, h, layout, name, &vertices, &extras);
  } else {
    ReadBinary(bytes, h, layout, name, &vertices, &extras);
  }
  return Organise(h, layout, std::move(vertices), extras, name);
}

std::string EncodePly(const PointCloud& cloud, float scale, PlyEncoding encoding) {
  const Eigen::Index n = cloud.size();
  const bool normals = cloud.has_normals();
  const bool grid = cloud.organised();
  // Vertex index of each point in the range grid, -1 for a missing return.
  std::vector<int32_t> index;
  Eigen::Index vertices = n;
  if (grid) {
    index.resize(static_cast<size_t>(n));
    vertices = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
      index[static_cast<size_t>(i)] = cloud.valid(i) ? static_cast<int32_t>(vertices++) : -1;
    }
  }
  std::string out = "ply\nformat ";
  out += encoding == PlyEncoding::kAscii                ? "ascii"
         : encoding == PlyEncoding::kBinaryLittleEndian ? "binary_little_endian"
                                                        : "binary_big_endian";
  out += " 1.0\ncomment written by kgrasp\n";
  if (grid) {
    out += "obj_info num_cols " + std::to_string(cloud.width) + "\nobj_info num_rows " +
           std::to_string(cloud.height) + "\n";
  }
  out += "element vertex " + std::to_string(vertices) +
         "\nproperty float x\nproperty float y\nproperty float z\n";
  if (normals) out += "property float nx\nproperty float ny\nproperty float nz\n";
  if (grid)
    out += "element range_grid " + std::to_string(n) + "\nproperty list uchar int vertex_indices\n";
  out += "end_header\n";

  const bool ascii = encoding == PlyEncoding::kAscii;
  const bool little = encoding == PlyEncoding::kBinaryLittleEndian;
  const int fields = normals ? 6 : 3;
  out.reserve(out.size() + static_cast<size_t>(vertices * fields) * (ascii ? 12 : sizeof(float)));
  for (Eigen::Index i = 0; i < n; ++i) {
    if (grid && index[static_cast<size_t>(i)] < 0) continue;
    for (int f = 0; f < fields; ++f) {
      const float v = f < 3 ? cloud.points(f, i) * scale : cloud.normals(f - 3, i);
      if (!ascii) {
        StoreRaw(v, little, &out);
        continue;
      }
      if (f > 0) out += ' ';
      AppendFloat(v, &out);
    }
    if (ascii) out += '\n';
  }
  for (size_t i = 0; i < index.size(); ++i) {
    const bool valid = index[i] >= 0;
    if (ascii) {
      out += valid ? "1 " + std::to_string(index[i]) + "\n" : "0\n";
    } else {
      StoreRaw(static_cast<uint8_t>(valid ? 1 : 0), little, &out);
      if (valid) StoreRaw(index[i], little, &out);
    }
  }
  return out;
}

}  // namespace kg

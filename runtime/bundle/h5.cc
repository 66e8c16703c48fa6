#include "runtime/bundle/h5.h"

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "runtime/common/error.h"

namespace kg::h5 {
namespace {

enum Kind { kFile = 1, kGroup, kDataset, kDataspace, kAttribute, kDatatype, kPlist };

// HDF5 prints its own error stack by default; kgrasp reports errors itself.
void SilenceHdf5() {
  static const bool silenced = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)silenced;
}

template <typename T>
hid_t NativeType();
template <>
hid_t NativeType<double>() {
  return H5T_NATIVE_DOUBLE;
}
template <>
hid_t NativeType<float>() {
  return H5T_NATIVE_FLOAT;
}
template <>
hid_t NativeType<std::int64_t>() {
  return H5T_NATIVE_INT64;
}
template <>
hid_t NativeType<std::int32_t>() {
  return H5T_NATIVE_INT32;
}
template <>
hid_t NativeType<std::uint8_t>() {
  return H5T_NATIVE_UINT8;
}

template <typename T>
DType DTypeOf();
template <>
DType DTypeOf<double>() {
  return DType::kFloat64;
}
template <>
DType DTypeOf<float>() {
  return DType::kFloat32;
}
template <>
DType DTypeOf<std::int64_t>() {
  return DType::kInt64;
}
template <>
DType DTypeOf<std::int32_t>() {
  return DType::kInt32;
}
template <>
DType DTypeOf<std::uint8_t>() {
  return DType::kUInt8;
}

const char* DTypeName(DType t) {
  switch (t) {
    case DType::kFloat64:
      return "float64";
    case DType::kFloat32:
      return "float32";
    case DType::kInt64:
      return "int64";
    case DType::kInt32:
      return "int32";
    case DType::kUInt8:
      return "uint8";
    default:
      return "other";
  }
}

DType Classify(hid_t type) {
  const H5T_class_t cls = H5Tget_class(type);
  const size_t size = H5Tget_size(type);
  if (cls == H5T_FLOAT)
    return size == 8 ? DType::kFloat64 : size == 4 ? DType::kFloat32 : DType::kOther;
  if (cls == H5T_INTEGER) {
    const bool is_signed = H5Tget_sign(type) == H5T_SGN_2;
    if (is_signed && size == 8) return DType::kInt64;
    if (is_signed && size == 4) return DType::kInt32;
    if (!is_signed && size == 1) return DType::kUInt8;
  }
  return DType::kOther;
}

// `first`: the index of data[0] in the dataset, for the message.
template <typename T>
void CheckFinite(const T* data, size_t n, const std::string& where, size_t first = 0) {
  if constexpr (std::is_floating_point_v<T>) {
    for (size_t i = 0; i < n; ++i) {
      if (!std::isfinite(data[i])) {
        throw InputError(where + ": non-finite value at element " + std::to_string(first + i));
      }
    }
  }
}

}  // namespace

Handle& Handle::operator=(Handle&& o) noexcept {
  if (this != &o) {
    Close();
    id_ = o.id_;
    kind_ = o.kind_;
    o.id_ = -1;
  }
  return *this;
}

Handle::~Handle() { Close(); }

void Handle::Close() {
  if (id_ < 0) return;
  if (H5Iis_valid(id_) > 0) {
    switch (kind_) {
      case kFile:
        H5Fclose(id_);
        break;
      case kGroup:
        H5Gclose(id_);
        break;
      case kDataset:
        H5Dclose(id_);
        break;
      case kDataspace:
        H5Sclose(id_);
        break;
      case kAttribute:
        H5Aclose(id_);
        break;
      case kDatatype:
        H5Tclose(id_);
        break;
      case kPlist:
        H5Pclose(id_);
        break;
      default:
        break;
    }
  }
  id_ = -1;
}

Group::Group(std::shared_ptr<Handle> file, Handle group, std::string file_name, std::string path)
    : file_(std::move(file)),
      group_(std::move(group)),
      file_name_(std::move(file_name)),
      path_(std::move(path)) {}

std::string Group::Where(const std::string& name) const {
  std::string p = path_;
  if (!name.empty()) p += (p == "/" ? "" : "/") + name;
  return file_name_ + ":" + p;
}

bool Group::Has(const std::string& name) const {
  return H5Lexists(group_.id(), name.c_str(), H5P_DEFAULT) > 0;
}

bool Group::IsGroup(const std::string& name) const {
  H5O_info_t info;
  if (!Has(name) || H5Oget_info_by_name(group_.id(), name.c_str(), &info, H5P_DEFAULT) < 0) {
    return false;
  }
  return info.type == H5O_TYPE_GROUP;
}

Group Group::CreateGroup(const std::string& name) {
  const hid_t g = H5Gcreate2(group_.id(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) throw InputError(Where(name) + ": cannot create group");
  const std::string p = path_ == "/" ? "/" + name : path_ + "/" + name;
  return Group(file_, Handle(g, kGroup), file_name_, p);
}

Group Group::OpenGroup(const std::string& name) const {
  if (!IsGroup(name)) throw InputError(Where(name) + ": missing group");
  const hid_t g = H5Gopen2(group_.id(), name.c_str(), H5P_DEFAULT);
  if (g < 0) throw InputError(Where(name) + ": cannot open group");
  const std::string p = path_ == "/" ? "/" + name : path_ + "/" + name;
  return Group(file_, Handle(g, kGroup), file_name_, p);
}

std::vector<std::string> Group::Children() const {
  std::vector<std::string> names;
  auto cb = [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
    static_cast<std::vector<std::string>*>(data)->push_back(name);
    return 0;
  };
  hsize_t idx = 0;
  if (H5Literate(group_.id(), H5_INDEX_NAME, H5_ITER_INC, &idx, cb, &names) < 0) {
    throw InputError(Where() + ": cannot list children (corrupt file?)");
  }
  std::sort(names.begin(), names.end());
  return names;
}

namespace {

template <typename T>
void WriteRaw(hid_t loc, const std::string& where, const std::string& name, const T* data,
              const std::vector<hsize_t>& dims) {
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), kDataspace);
  if (!space.valid()) throw InputError(where + ": cannot create dataspace");
  Handle plist(H5Pcreate(H5P_DATASET_CREATE), kPlist);
  size_t total = 1;
  for (hsize_t d : dims) total *= d;
  if (total > 4096) {
    // Large arrays are chunked with a Fletcher-32 checksum per chunk, so a
    // damaged array is refused when read. They are not compressed: inflating
    // the PPF tables cost about 10 ms per model at every start of the runtime.
    std::vector<hsize_t> chunk = dims;
    const hsize_t rows = std::max<hsize_t>(
        1, std::min<hsize_t>(dims[0], (1 << 16) / std::max<hsize_t>(1, total / dims[0])));
    chunk[0] = rows;
    H5Pset_chunk(plist.id(), static_cast<int>(chunk.size()), chunk.data());
    H5Pset_fletcher32(plist.id());
  }
  Handle ds(H5Dcreate2(loc, name.c_str(), NativeType<T>(), space.id(), H5P_DEFAULT, plist.id(),
                       H5P_DEFAULT),
            kDataset);
  if (!ds.valid()) throw InputError(where + ": cannot create dataset (exists already?)");
  if (total > 0 && H5Dwrite(ds.id(), NativeType<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) {
    throw InputError(where + ": write failed");
  }
}

}  // namespace

template <typename T>
void Group::WriteMatrix(const std::string& name,
                        const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& m) {
  const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rm = m;
  WriteRaw<T>(group_.id(), Where(name), name, rm.data(),
              {static_cast<hsize_t>(m.rows()), static_cast<hsize_t>(m.cols())});
}

template <typename T>
void Group::WriteVector(const std::string& name, const std::vector<T>& v) {
  WriteRaw<T>(group_.id(), Where(name), name, v.data(), {static_cast<hsize_t>(v.size())});
}

namespace {

Handle OpenDataset(hid_t loc, const std::string& where, const std::string& name) {
  if (H5Lexists(loc, name.c_str(), H5P_DEFAULT) <= 0) throw InputError(where + ": missing dataset");
  H5O_info_t info;
  if (H5Oget_info_by_name(loc, name.c_str(), &info, H5P_DEFAULT) < 0 ||
      info.type != H5O_TYPE_DATASET) {
    throw InputError(where + ": missing dataset");
  }
  Handle ds(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), kDataset);
  if (!ds.valid()) throw InputError(where + ": cannot open dataset");
  return ds;
}

DatasetInfo Describe(hid_t ds, const std::string& where) {
  Handle space(H5Dget_space(ds), kDataspace);
  Handle type(H5Dget_type(ds), kDatatype);
  if (!space.valid() || !type.valid()) throw InputError(where + ": corrupt dataset header");
  const int rank = H5Sget_simple_extent_ndims(space.id());
  if (rank < 0) throw InputError(where + ": corrupt dataspace");
  std::vector<hsize_t> dims(rank);
  H5Sget_simple_extent_dims(space.id(), dims.data(), nullptr);
  DatasetInfo info;
  info.shape.assign(dims.begin(), dims.end());
  info.dtype = Classify(type.id());
  return info;
}

}  // namespace

DatasetInfo Group::Info(const std::string& name) const {
  const Handle ds = OpenDataset(group_.id(), Where(name), name);
  return Describe(ds.id(), Where(name));
}

namespace {

template <typename T>
void ReadRaw(hid_t loc, const std::string& where, const std::string& name, T* out, size_t n) {
  Handle ds(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), kDataset);
  if (!ds.valid()) throw InputError(where + ": cannot open dataset");
  if (n > 0 && H5Dread(ds.id(), NativeType<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out) < 0) {
    throw InputError(where + ": read failed (truncated or corrupt file)");
  }
  CheckFinite(out, n, where);
}

std::string ShapeText(const std::vector<std::int64_t>& shape) {
  std::ostringstream s;
  s << "(";
  for (size_t i = 0; i < shape.size(); ++i) s << (i ? " x " : "") << shape[i];
  s << ")";
  return s.str();
}

}  // namespace

template <typename T>
Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> Group::ReadMatrix(const std::string& name,
                                                                   std::int64_t rows,
                                                                   std::int64_t cols) const {
  const DatasetInfo info = Info(name);
  if (info.shape.size() != 2) {
    throw InputError(Where(name) + ": expected a 2-D dataset, got shape " + ShapeText(info.shape));
  }
  if (info.dtype != DTypeOf<T>()) {
    throw InputError(Where(name) + ": expected " + DTypeName(DTypeOf<T>()) + ", got " +
                     DTypeName(info.dtype));
  }
  if ((rows >= 0 && info.shape[0] != rows) || (cols >= 0 && info.shape[1] != cols)) {
    throw InputError(Where(name) + ": expected shape (" + (rows >= 0 ? std::to_string(rows) : "*") +
                     " x " + (cols >= 0 ? std::to_string(cols) : "*") + "), got " +
                     ShapeText(info.shape));
  }
  Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rm(info.shape[0],
                                                                       info.shape[1]);
  ReadRaw<T>(group_.id(), Where(name), name, rm.data(), static_cast<size_t>(rm.size()));
  return rm;
}

template <typename T>
std::vector<T> Group::ReadVector(const std::string& name, std::int64_t size) const {
  const DatasetInfo info = Info(name);
  if (info.shape.size() != 1) {
    throw InputError(Where(name) + ": expected a 1-D dataset, got shape " + ShapeText(info.shape));
  }
  if (info.dtype != DTypeOf<T>()) {
    throw InputError(Where(name) + ": expected " + DTypeName(DTypeOf<T>()) + ", got " +
                     DTypeName(info.dtype));
  }
  if (size >= 0 && info.shape[0] != size) {
    throw InputError(Where(name) + ": expected " + std::to_string(size) + " elements, got " +
                     std::to_string(info.shape[0]));
  }
  std::vector<T> v(info.shape[0]);
  ReadRaw<T>(group_.id(), Where(name), name, v.data(), v.size());
  return v;
}

template <typename T>
std::int64_t Group::ReadRowBlocks(
    const std::string& name, std::int64_t rows, std::int64_t cols,
    const std::function<void(std::int64_t first_row, std::int64_t count, const T* values)>& consume)
    const {
  const std::string where = Where(name);
  const Handle ds = OpenDataset(group_.id(), where, name);
  const DatasetInfo info = Describe(ds.id(), where);
  const int rank = cols == 0 ? 1 : 2;
  if (static_cast<int>(info.shape.size()) != rank) {
    throw InputError(where + ": expected a " + std::to_string(rank) + "-D dataset, got shape " +
                     ShapeText(info.shape));
  }
  if (info.dtype != DTypeOf<T>()) {
    throw InputError(where + ": expected " + DTypeName(DTypeOf<T>()) + ", got " +
                     DTypeName(info.dtype));
  }
  if ((rows >= 0 && info.shape[0] != rows) || (rank == 2 && info.shape[1] != cols)) {
    throw InputError(where + ": expected shape (" + (rows >= 0 ? std::to_string(rows) : "*") +
                     (rank == 2 ? " x " + std::to_string(cols) : "") + "), got " +
                     ShapeText(info.shape));
  }
  const hsize_t total_rows = static_cast<hsize_t>(info.shape[0]);
  const hsize_t width = rank == 2 ? static_cast<hsize_t>(cols) : 1;
  if (total_rows == 0 || width == 0) return info.shape[0];
  // A block is one chunk of a chunked dataset (each chunk is then read and
  // checksummed once), or 64 Ki values of another.
  hsize_t block = std::max<hsize_t>(1, (hsize_t{1} << 16) / width);
  const Handle plist(H5Dget_create_plist(ds.id()), kPlist);
  if (plist.valid() && H5Pget_layout(plist.id()) == H5D_CHUNKED) {
    hsize_t chunk[2] = {0, 0};
    if (H5Pget_chunk(plist.id(), rank, chunk) == rank && chunk[0] > 0) block = chunk[0];
  }
  block = std::min(block, total_rows);
  std::vector<T> buffer(block * width);
  const Handle file_space(H5Dget_space(ds.id()), kDataspace);
  for (hsize_t first = 0; first < total_rows; first += block) {
    const hsize_t start[2] = {first, 0};
    const hsize_t count[2] = {std::min(block, total_rows - first), width};
    const Handle memory_space(H5Screate_simple(rank, count, nullptr), kDataspace);
    if (!file_space.valid() || !memory_space.valid() ||
        H5Sselect_hyperslab(file_space.id(), H5S_SELECT_SET, start, nullptr, count, nullptr) < 0 ||
        H5Dread(ds.id(), NativeType<T>(), memory_space.id(), file_space.id(), H5P_DEFAULT,
                buffer.data()) < 0) {
      throw InputError(where + ": read failed (truncated or corrupt file)");
    }
    CheckFinite(buffer.data(), count[0] * width, where, first * width);
    consume(static_cast<std::int64_t>(first), static_cast<std::int64_t>(count[0]), buffer.data());
  }
  return info.shape[0];
}

#define KG_H5_INSTANTIATE(T)                                                                    \
  template void Group::WriteMatrix<T>(const std::string&,                                       \
                                      const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>&); \
  template void Group::WriteVector<T>(const std::string&, const std::vector<T>&);               \
  template Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> Group::ReadMatrix<T>(               \
      const std::string&, std::int64_t, std::int64_t) const;                                    \
  template std::vector<T> Group::ReadVector<T>(const std::string&, std::int64_t) const;         \
  template std::int64_t Group::ReadRowBlocks<T>(                                                \
      const std::string&, std::int64_t, std::int64_t,                                           \
      const std::function<void(std::int64_t, std::int64_t, const T*)>&) const;
KG_H5_INSTANTIATE(double)
KG_H5_INSTANTIATE(float)
KG_H5_INSTANTIATE(std::int64_t)
KG_H5_INSTANTIATE(std::int32_t)
KG_H5_INSTANTIATE(std::uint8_t)
#undef KG_H5_INSTANTIATE

namespace {

void WriteAttrRaw(hid_t loc, const std::string& where, const std::string& name, hid_t type,
                  const void* data) {
  if (H5Aexists(loc, name.c_str()) > 0) H5Adelete(loc, name.c_str());
  Handle space(H5Screate(H5S_SCALAR), kDataspace);
  Handle attr(H5Acreate2(loc, name.c_str(), type, space.id(), H5P_DEFAULT, H5P_DEFAULT),
              kAttribute);
  if (!attr.valid() || H5Awrite(attr.id(), type, data) < 0) {
    throw InputError(where + ": cannot write attribute '" + name + "'");
  }
}

Handle OpenAttr(hid_t loc, const std::string& where, const std::string& name) {
  if (H5Aexists(loc, name.c_str()) <= 0)
    throw InputError(where + ": missing attribute '" + name + "'");
  Handle attr(H5Aopen(loc, name.c_str(), H5P_DEFAULT), kAttribute);
  if (!attr.valid()) throw InputError(where + ": cannot open attribute '" + name + "'");
  return attr;
}

}  // namespace

void Group::SetAttr(const std::string& name, const std::string& value) {
  Handle type(H5Tcopy(H5T_C_S1), kDatatype);
  H5Tset_size(type.id(), std::max<size_t>(1, value.size()));
  H5Tset_strpad(type.id(), H5T_STR_NULLPAD);
  std::string padded = value.empty() ? std::string(1, '\0') : value;
  WriteAttrRaw(group_.id(), Where(), name, type.id(), padded.data());
}

void Group::SetAttr(const std::string& name, double value) {
  WriteAttrRaw(group_.id(), Where(), name, H5T_NATIVE_DOUBLE, &value);
}

void Group::SetAttr(const std::string& name, std::int64_t value) {
  WriteAttrRaw(group_.id(), Where(), name, H5T_NATIVE_INT64, &value);
}

bool Group::HasAttr(const std::string& name) const {
  return H5Aexists(group_.id(), name.c_str()) > 0;
}

std::string Group::GetString(const std::string& name) const {
  Handle attr = OpenAttr(group_.id(), Where(), name);
  Handle type(H5Aget_type(attr.id()), kDatatype);
  if (H5Tget_class(type.id()) != H5T_STRING || H5Tis_variable_str(type.id()) > 0) {
    throw InputError(Where() + ": attribute '" + name + "' is not a fixed-length string");
  }
  const size_t size = H5Tget_size(type.id());
  std::string value(size, '\0');
  if (H5Aread(attr.id(), type.id(), value.data()) < 0) {
    throw InputError(Where() + ": cannot read attribute '" + name + "'");
  }
  value.resize(std::find(value.begin(), value.end(), '\0') - value.begin());
  return value;
}

double Group::GetDouble(const std::string& name) const {
  Handle attr = OpenAttr(group_.id(), Where(), name);
  double v = 0;
  if (H5Aread(attr.id(), H5T_NATIVE_DOUBLE, &v) < 0) {
    throw InputError(Where() + ": attribute '" + name + "' is not numeric");
  }
  if (!std::isfinite(v)) throw InputError(Where() + ": attribute '" + name + "' is not finite");
  return v;
}

std::int64_t Group::GetInt(const std::string& name) const {
  Handle attr = OpenAttr(group_.id(), Where(), name);
  Handle type(H5Aget_type(attr.id()), kDatatype);
  if (H5Tget_class(type.id()) != H5T_INTEGER) {
    throw InputError(Where() + ": attribute '" + name + "' is not an integer");
  }
  std::int64_t v = 0;
  if (H5Aread(attr.id(), H5T_NATIVE_INT64, &v) < 0) {
    throw InputError(Where() + ": cannot read attribute '" + name + "'");
  }
  return v;
}

std::vector<std::pair<std::string, std::string>> Group::AttributesAsText() const {
  std::vector<std::string> names;
  auto cb = [](hid_t, const char* name, const H5A_info_t*, void* data) -> herr_t {
    static_cast<std::vector<std::string>*>(data)->push_back(name);
    return 0;
  };
  hsize_t idx = 0;
  H5Aiterate2(group_.id(), H5_INDEX_NAME, H5_ITER_INC, &idx, cb, &names);
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& n : names) {
    Handle attr = OpenAttr(group_.id(), Where(), n);
    Handle type(H5Aget_type(attr.id()), kDatatype);
    const H5T_class_t cls = H5Tget_class(type.id());
    std::string text;
    if (cls == H5T_STRING) {
      text = GetString(n);
    } else if (cls == H5T_INTEGER) {
      text = std::to_string(GetInt(n));
    } else if (cls == H5T_FLOAT) {
      std::ostringstream s;
      s.precision(10);
      s << GetDouble(n);
      text = s.str();
    } else {
      text = "<unsupported type>";
    }
    out.emplace_back(n, text);
  }
  return out;
}

File File::Create(const std::string& path) {
  SilenceHdf5();
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), kPlist);
  H5Pset_fclose_degree(fapl.id(), H5F_CLOSE_STRONG);
  const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.id());
  if (f < 0) throw InputError(path + ": cannot create HDF5 file");
  return File(std::make_shared<Handle>(f, kFile), path);
}

File File::CreateInMemory(const std::string& name, std::int64_t userblock_bytes) {
  SilenceHdf5();
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), kPlist);
  H5Pset_fclose_degree(fapl.id(), H5F_CLOSE_STRONG);
  if (H5Pset_fapl_core(fapl.id(), std::size_t{1} << 20, /*backing_store=*/0) < 0)
    throw InputError(name + ": cannot set up an in-memory HDF5 file");
  Handle fcpl(H5Pcreate(H5P_FILE_CREATE), kPlist);
  if (userblock_bytes > 0 && H5Pset_userblock(fcpl.id(), static_cast<hsize_t>(userblock_bytes)) < 0)
    throw ArgumentError(name + ": invalid HDF5 user block size " + std::to_string(userblock_bytes));
  const hid_t f = H5Fcreate(name.c_str(), H5F_ACC_TRUNC, fcpl.id(), fapl.id());
  if (f < 0) throw InputError(name + ": cannot create an in-memory HDF5 file");
  return File(std::make_shared<Handle>(f, kFile), name);
}

std::string File::CloseToImage() {
  if (!handle_ || !handle_->valid()) throw ArgumentError(path_ + ": file already closed");
  const hid_t f = handle_->id();
  std::string image;
  bool ok = H5Fflush(f, H5F_SCOPE_GLOBAL) >= 0;
  const ssize_t size = ok ? H5Fget_file_image(f, nullptr, 0) : -1;
  ok = size > 0;
  if (ok) {
    image.resize(static_cast<std::size_t>(size));
    ok = H5Fget_file_image(f, image.data(), image.size()) == size;
  }
  handle_->Close();
  if (!ok) throw InputError(path_ + ": cannot take the in-memory HDF5 file's image");
  return image;
}

File File::OpenReadOnly(const std::string& path) {
  SilenceHdf5();
  if (H5Fis_hdf5(path.c_str()) <= 0) {
    throw InputError(path + ": not an HDF5 file (missing, truncated or corrupt)");
  }
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), kPlist);
  H5Pset_fclose_degree(fapl.id(), H5F_CLOSE_STRONG);
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.id());
  if (f < 0) throw InputError(path + ": cannot open HDF5 file (truncated or corrupt)");
  return File(std::make_shared<Handle>(f, kFile), path);
}

Group File::Root() const {
  const hid_t g = H5Gopen2(handle_->id(), "/", H5P_DEFAULT);
  if (g < 0) throw InputError(path_ + ": cannot open root group");
  return Group(handle_, Handle(g, kGroup), path_, "/");
}

void File::Close() {
  if (handle_ && handle_->valid()) {
    const bool flushed = H5Fflush(handle_->id(), H5F_SCOPE_GLOBAL) >= 0;
    handle_->Close();
    if (!flushed) throw InputError(path_ + ": flush failed");
  }
}

}  // namespace kg::h5

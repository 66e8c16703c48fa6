#pragma once
// A small RAII layer over the HDF5 C API: files, groups, 1-D/2-D numeric
// datasets and scalar attributes. Every failure throws kg::InputError naming
// the file and the object path, e.g. "mug.h5:/ppf/keys: expected 2 columns, got 3".
//
// Matrices are stored row-major as (rows x cols) datasets, so an Eigen
// (3 x N) matrix appears in HDF5 tools as 3 rows of N values.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace kg::h5 {

// Owns one HDF5 identifier and closes it with the matching H5*close.
class Handle {
 public:
  Handle() = default;
  Handle(std::int64_t id, int kind) : id_(id), kind_(kind) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(o.id_), kind_(o.kind_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept;
  ~Handle();
  std::int64_t id() const { return id_; }
  bool valid() const { return id_ >= 0; }
  void Close();

 private:
  std::int64_t id_ = -1;
  int kind_ = 0;
};

// Element types a dataset can hold.
enum class DType { kFloat64, kFloat32, kInt64, kInt32, kUInt8, kOther };

// Shape and type of a dataset, for validation and `bundle inspect`.
struct DatasetInfo {
  std::vector<std::int64_t> shape;  // (rows) or (rows x cols)
  DType dtype = DType::kOther;
};

class Group {
 public:
  Group(std::shared_ptr<Handle> file, Handle group, std::string file_name, std::string path);

  const std::string& path() const { return path_; }
  const std::string& file_name() const { return file_name_; }
  // "file.h5:/group/name": the prefix every error message carries.
  std::string Where(const std::string& name = "") const;

  bool Has(const std::string& name) const;
  Group CreateGroup(const std::string& name);
  Group OpenGroup(const std::string& name) const;
  // Names of the direct children (groups and datasets), sorted.
  std::vector<std::string> Children() const;
  bool IsGroup(const std::string& name) const;

  // Datasets. T is double, float, std::int64_t, std::int32_t or std::uint8_t.
  template <typename T>
  void WriteMatrix(const std::string& name,
                   const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& m);
  template <typename T>
  void WriteVector(const std::string& name, const std::vector<T>& v);
  // Reads a 2-D dataset; `rows`/`cols` >= 0 demand that size. Floating
  // datasets are checked to be finite.
  template <typename T>
  Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> ReadMatrix(const std::string& name,
                                                              std::int64_t rows = -1,
                                                              std::int64_t cols = -1) const;
  // Reads a 1-D dataset; `size` >= 0 demands that length.
  template <typename T>
  std::vector<T> ReadVector(const std::string& name, std::int64_t size = -1) const;
  // Streams a large dataset into the caller's own layout without holding it
  // twice: reads the 2-D (rows x cols) dataset `name`, or the 1-D (rows) one
  // when `cols` is 0, a block of rows at a time (the dataset's chunks), in
  // order, and calls consume(first_row, count, values) with each block's
  // values, row-major (count x max(cols, 1)), in a buffer reused between
  // blocks. `rows` >= 0 demands that many rows. Floating datasets are
  // checked to be finite. Returns the number of rows.
  template <typename T>
  std::int64_t ReadRowBlocks(const std::string& name, std::int64_t rows, std::int64_t cols,
                             const std::function<void(std::int64_t first_row, std::int64_t count,
                                                      const T* values)>& consume) const;
  DatasetInfo Info(const std::string& name) const;

  // Scalar attributes on this group.
  void SetAttr(const std::string& name, const std::string& value);
  void SetAttr(const std::string& name, const char* value) { SetAttr(name, std::string(value)); }
  void SetAttr(const std::string& name, double value);
  void SetAttr(const std::string& name, std::int64_t value);
  bool HasAttr(const std::string& name) const;
  std::string GetString(const std::string& name) const;
  double GetDouble(const std::string& name) const;
  std::int64_t GetInt(const std::string& name) const;
  // Every attribute rendered as text, for inspection.
  std::vector<std::pair<std::string, std::string>> AttributesAsText() const;

 private:
  std::shared_ptr<Handle> file_;
  Handle group_;
  std::string file_name_;
  std::string path_;
};

// An HDF5 file: create (truncating) for writing, or open read-only.
class File {
 public:
  static File Create(const std::string& path);
  // A file held in memory (HDF5's core driver, no disk I/O), for writers that
  // put the bytes on disk themselves: CloseToImage() hands them out. `name`
  // is for messages; `userblock_bytes` (0, or a power of two >= 512) are
  // reserved at the start of the image for the caller (bundle_seal.h).
  static File CreateInMemory(const std::string& name, std::int64_t userblock_bytes = 0);
  static File OpenReadOnly(const std::string& path);
  Group Root() const;
  // Flushes and closes; groups handed out earlier keep the file open until
  // they are destroyed, so close them first.
  void Close();
  // Flushes, closes and returns the bytes of a CreateInMemory file, from the
  // superblock on: a reserved user block is not part of them (prepend it).
  std::string CloseToImage();

 private:
  File(std::shared_ptr<Handle> h, std::string path)
      : handle_(std::move(h)), path_(std::move(path)) {}
  std::shared_ptr<Handle> handle_;
  std::string path_;
};

}  // namespace kg::h5

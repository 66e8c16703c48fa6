#include "runtime/bundle/bundle_seal.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <string>
#include <vector>

#include "runtime/common/atomic_file.h"
#include "runtime/common/crc32c.h"
#include "runtime/common/error.h"
#include "runtime/common/file_bytes.h"

namespace kg {
namespace {

constexpr char kMagic[16] = "kgrasp-bundle\n";
constexpr std::uint32_t kSealVersion = 1;
constexpr std::size_t kCrcOffset = 20;
constexpr std::size_t kSizeOffset = 24;

// An open file descriptor, closed on scope exit.
class Fd {
 public:
  Fd(const std::filesystem::path& path, int flags) : path_(path), fd_(::open(path.c_str(), flags)) {
    if (fd_ < 0) Fail("cannot open");
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }
  [[noreturn]] void Fail(const std::string& what) const {
    throw InputError(path_.string() + ": " + what + ": " + std::strerror(errno));
  }
  std::int64_t Size() const {
    struct stat st {};
    if (::fstat(fd_, &st) != 0) Fail("cannot stat");
    return st.st_size;
  }
  // Reads exactly `n` bytes at `offset`; false at end of file.
  bool ReadAt(void* buf, std::size_t n, std::int64_t offset) const {
    auto* p = static_cast<char*>(buf);
    while (n > 0) {
      const ssize_t got = ::pread(fd_, p, n, offset);
      if (got < 0) {
        if (errno == EINTR) continue;
        Fail("cannot read");
      }
      if (got == 0) return false;
      p += got;
      n -= static_cast<std::size_t>(got);
      offset += got;
    }
    return true;
  }

 private:
  std::filesystem::path path_;
  int fd_;
};

template <typename T>
T LoadLe(const unsigned char* p) {
  T v = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i) v |= static_cast<T>(p[i]) << (8 * i);
  return v;
}

template <typename T>
void StoreLe(unsigned char* p, T v) {
  for (std::size_t i = 0; i < sizeof(T); ++i) p[i] = static_cast<unsigned char>(v >> (8 * i));
}

// CRC-32C of the file from byte kBundleSealBytes to its end, continuing from `crc`.
std::uint32_t CrcOfBody(const Fd& fd, std::int64_t size, std::uint32_t crc) {
  std::vector<unsigned char> buf(std::size_t{1} << 20);
  for (std::int64_t off = kBundleSealBytes; off < size;) {
    const auto n = static_cast<std::size_t>(
        std::min<std::int64_t>(static_cast<std::int64_t>(buf.size()), size - off));
    if (!fd.ReadAt(buf.data(), n, off)) break;
    crc = Crc32c(buf.data(), n, crc);
    off += static_cast<std::int64_t>(n);
  }
  return crc;
}

std::string Rebuild() { return "; rebuild it (kgrasp bundle build, or make demo)"; }

}  // namespace

void SealBundleImage(std::string& image) {
  if (image.size() < static_cast<std::size_t>(kBundleSealBytes)) {
    throw ArgumentError("cannot seal an HDF5 image of " + std::to_string(image.size()) +
                        " bytes, shorter than the " + std::to_string(kBundleSealBytes) +
                        "-byte user block");
  }
  auto* block = reinterpret_cast<unsigned char*>(image.data());
  std::memset(block, 0, kBundleSealBytes);
  std::memcpy(block, kMagic, sizeof(kMagic));
  StoreLe<std::uint32_t>(block + 16, kSealVersion);
  StoreLe<std::uint64_t>(block + kSizeOffset, static_cast<std::uint64_t>(image.size()));
  StoreLe<std::uint32_t>(block + kCrcOffset, Crc32c(image.data(), image.size()));
}

void SealBundleFile(const std::filesystem::path& path) {
  std::string image = ReadFileBytes(path, "the bundle");
  if (image.size() < static_cast<std::size_t>(kBundleSealBytes)) {
    throw InputError(path.string() + ": cannot seal: " + std::to_string(image.size()) +
                     " bytes, shorter than the " + std::to_string(kBundleSealBytes) +
                     "-byte user block");
  }
  SealBundleImage(image);
  WriteFileAtomically(path, image);
}

void VerifyBundleSeal(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw InputError(path.string() + ": no such file");
  const Fd fd(path, O_RDONLY | O_CLOEXEC);
  const std::int64_t size = fd.Size();
  std::array<unsigned char, kBundleSealBytes> block{};
  if (size < kBundleSealBytes || !fd.ReadAt(block.data(), block.size(), 0) ||
      std::memcmp(block.data(), kMagic, sizeof(kMagic)) != 0) {
    throw InputError(path.string() +
                     ": not a sealed kgrasp bundle (no seal in its first 512 bytes: another "
                     "file, a truncated one, or a bundle written before bundles were sealed)" +
                     Rebuild());
  }
  const auto version = LoadLe<std::uint32_t>(block.data() + 16);
  if (version != kSealVersion) {
    throw InputError(path.string() + ": unknown bundle seal version " + std::to_string(version) +
                     " (this kgrasp reads version " + std::to_string(kSealVersion) +
                     "), or a corrupt seal" + Rebuild());
  }
  const auto recorded = LoadLe<std::uint64_t>(block.data() + kSizeOffset);
  if (recorded != static_cast<std::uint64_t>(size)) {
    throw InputError(
        path.string() + ": " +
        (recorded > static_cast<std::uint64_t>(size) ? "truncated" : "longer than written") +
        ": the seal records " + std::to_string(recorded) + " bytes, the file has " +
        std::to_string(size) + Rebuild());
  }
  const auto stored = LoadLe<std::uint32_t>(block.data() + kCrcOffset);
  StoreLe<std::uint32_t>(block.data() + kCrcOffset, 0);
  const std::uint32_t crc = CrcOfBody(fd, size, Crc32c(block.data(), block.size()));
  if (crc != stored) {
    throw InputError(path.string() +
                     ": corrupt: the checksum does not match (the file changed after it was "
                     "written)" +
                     Rebuild());
  }
}

}  // namespace kg

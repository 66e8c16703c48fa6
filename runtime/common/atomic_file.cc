#include "runtime/common/atomic_file.h"

#include <unistd.h>

#include <fstream>
#include <system_error>

#include "runtime/common/error.h"

namespace kg {

void WriteAtomically(const std::filesystem::path& path,
                     const std::function<void(const std::filesystem::path& tmp)>& write) {
  std::filesystem::path tmp = path;
  tmp += ".tmp." + std::to_string(::getpid()) + path.extension().string();
  std::error_code ec;
  try {
    write(tmp);
  } catch (...) {
    std::filesystem::remove(tmp, ec);
    throw;
  }
  if (!std::filesystem::is_regular_file(tmp, ec)) {
    std::filesystem::remove(tmp, ec);
    throw InputError(path.string() + ": cannot write (is the folder writable?)");
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    const std::string why = ec.message();
    std::filesystem::remove(tmp, ec);
    throw InputError(path.string() + ": cannot move into place: " + why);
  }
}

void WriteStreamAtomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream& out)>& write) {
  WriteAtomically(path, [&](const std::filesystem::path& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out)
      throw InputError(path.string() + ": cannot open for writing (is the folder writable?)");
    write(out);
    out.flush();
    if (!out) throw InputError(path.string() + ": write failed");
  });
}

void WriteFileAtomically(const std::filesystem::path& path, const std::string& text) {
  WriteStreamAtomically(path, [&](std::ostream& out) { out << text; });
}

}  // namespace kg

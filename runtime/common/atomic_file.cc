#include "runtime/common/atomic_file.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

#include "runtime/common/error.h"

namespace kg {

void RemoveStaleTemporaries(const std::filesystem::path& path) {
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  const std::string prefix = path.filename().string() + ".tmp.";
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string rest = name.substr(prefix.size());
    const std::size_t digits = rest.find_first_not_of("0123456789");
    if (digits == 0 || rest.empty()) continue;
    const long pid = std::stol(rest.substr(0, digits));
    if (pid <= 0 || (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)) {
      std::filesystem::remove(entry.path(), ec);
    }
  }
}

void WriteAtomically(const std::filesystem::path& path,
                     const std::function<void(const std::filesystem::path& tmp)>& write) {
  RemoveStaleTemporaries(path);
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
    errno = 0;
    write(out);
    out.flush();
    if (!out) {
      const int e = errno;
      throw InputError(path.string() + ": write failed" +
                       (e != 0 ? std::string(": ") + std::strerror(e) : std::string()) +
                       " (disk full, or over a file-size limit?)");
    }
  });
}

void CheckOutputFolder(const std::filesystem::path& path) {
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  if (!std::filesystem::is_directory(dir))
    throw InputError(path.string() + ": output folder '" + dir.string() + "' does not exist");
}

void WriteFileAtomically(const std::filesystem::path& path, const std::string& text) {
  WriteStreamAtomically(path, [&](std::ostream& out) { out << text; });
}

}  // namespace kg

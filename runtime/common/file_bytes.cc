#include "runtime/common/file_bytes.h"

#include <algorithm>
#include <fstream>

#include "runtime/common/error.h"

namespace kg {

std::string ReadFileBytes(const std::filesystem::path& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw InputError(path.string() + ": cannot open " + what);
  const std::streamoff size = in.tellg();
  std::string bytes(static_cast<std::size_t>(std::max<std::streamoff>(size, 0)), '\0');
  in.seekg(0);
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (size < 0 || in.gcount() != size) throw InputError(path.string() + ": cannot read " + what);
  return bytes;
}

}  // namespace kg

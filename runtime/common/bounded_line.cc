#include "runtime/common/bounded_line.h"

#include "runtime/common/error.h"

namespace kg {

bool GetBoundedLine(std::istream& in, std::string* line, const std::string& name, int line_no,
                    std::size_t max_bytes) {
  line->clear();
  std::streambuf* buf = in.rdbuf();
  for (;;) {
    const int c = buf->sbumpc();
    if (c == std::char_traits<char>::eof()) {
      in.setstate(line->empty() ? std::ios::eofbit | std::ios::failbit : std::ios::eofbit);
      return !line->empty();
    }
    if (c == '\n') return true;
    if (line->size() == max_bytes) {
      throw InputError(name + ":" + std::to_string(line_no) + ": the line is longer than " +
                       std::to_string(max_bytes) + " bytes (is this a text file of this kind?)");
    }
    line->push_back(static_cast<char>(c));
  }
}

}  // namespace kg

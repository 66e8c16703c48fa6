#pragma once
// Line reading with a bound, for text formats of outside input: a file that is
// one endless line (a binary file given by mistake, a 1 GB row) is refused
// after `max_bytes` instead of being read into memory whole.

#include <cstddef>
#include <istream>
#include <string>

namespace kg {

// The longest line a text reader here accepts by default.
inline constexpr std::size_t kMaxLineBytes = std::size_t{1} << 20;

// Like std::getline(in, *line): reads up to '\n' (dropped) and returns false
// at the end of the input with nothing read. Throws kg::InputError naming
// `name` and the line number `line_no` when the line has more than
// `max_bytes` bytes; at most `max_bytes` + 1 are read.
bool GetBoundedLine(std::istream& in, std::string* line, const std::string& name, int line_no,
                    std::size_t max_bytes = kMaxLineBytes);

}  // namespace kg

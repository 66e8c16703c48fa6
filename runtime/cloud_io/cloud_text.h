#pragma once
// The text parts of point cloud files (PCD and PLY headers, ASCII data):
// lines, words and numbers, parsed strictly and independently of the C
// locale. Internal to runtime/cloud_io.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace kg {

// Walks a text line by line. A line ends at '\n' (not included) or at the
// end of the text; a '\r' before the '\n' is dropped.
class LineCursor {
 public:
  // Starts at byte `offset` of `text`; the first line returned is numbered
  // `first_line`.
  explicit LineCursor(std::string_view text, size_t offset = 0, size_t first_line = 1);

  // Sets `line` to the next line and returns true, or returns false at the
  // end of the text.
  bool Next(std::string_view* line);
  // Number of the line Next last returned (1-based in the whole text).
  size_t line_number() const { return line_number_; }
  // Where the next line starts, in bytes from the start of the text.
  size_t offset() const { return offset_; }

 private:
  std::string_view text_;
  size_t offset_;
  size_t line_number_;
};

// Splits `line` at runs of spaces, tabs and carriage returns into `words`
// (cleared first; the views point into `line`).
void SplitWords(std::string_view line, std::vector<std::string_view>* words);

// Each parses the whole of `word` and returns false when it is not such a
// number or does not fit. ParseFloat takes decimal floats with an optional
// sign, "nan" and "inf" in any case; a value too small for a float reads as
// the nearest float (0 or subnormal), one too large is rejected.
bool ParseFloat(std::string_view word, float* value);
bool ParseUint(std::string_view word, uint64_t* value);
bool ParseInt(std::string_view word, int64_t* value);

// Appends the shortest decimal that reads back as exactly `value` ("nan" for
// a NaN, "inf" / "-inf").
void AppendFloat(float value, std::string* out);

// `text` in single quotes for an error message: at most 40 characters, any
// byte outside printable ASCII shown as '?'.
std::string Quoted(std::string_view text);

}  // namespace kg

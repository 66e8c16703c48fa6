#include "runtime/cloud_io/cloud_text.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

namespace kg {

LineCursor::LineCursor(std::string_view text, size_t offset, size_t first_line)
    : text_(text), offset_(offset), line_number_(first_line - 1) {}

bool LineCursor::Next(std::string_view* line) {
  if (offset_ >= text_.size()) return false;
  const size_t end = text_.find('\n', offset_);
  const size_t stop = end == std::string_view::npos ? text_.size() : end;
  *line = text_.substr(offset_, stop - offset_);
  if (!line->empty() && line->back() == '\r') line->remove_suffix(1);
  offset_ = end == std::string_view::npos ? text_.size() : end + 1;
  ++line_number_;
  return true;
}

void SplitWords(std::string_view line, std::vector<std::string_view>* words) {
  words->clear();
  const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    const size_t start = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    if (i > start) words->push_back(line.substr(start, i - start));
  }
}

bool ParseFloat(std::string_view word, float* value) {
  // from_chars takes no leading '+'.
  if (word.size() > 1 && word[0] == '+' && word[1] != '-' && word[1] != '+') word.remove_prefix(1);
  const char* end = word.data() + word.size();
  const auto [ptr, ec] = std::from_chars(word.data(), end, *value);
  if (ptr != end || word.empty()) return false;
  if (ec == std::errc()) return true;
  if (ec != std::errc::result_out_of_range) return false;
  // Out of a float's range: fine when it only underflows.
  double wide = 0;
  const auto [wide_ptr, wide_ec] = std::from_chars(word.data(), end, wide);
  if (wide_ec != std::errc() || wide_ptr != end ||
      std::fabs(wide) > std::numeric_limits<float>::max()) {
    return false;
  }
  *value = static_cast<float>(wide);
  return true;
}

bool ParseUint(std::string_view word, uint64_t* value) {
  const char* end = word.data() + word.size();
  const auto [ptr, ec] = std::from_chars(word.data(), end, *value);
  return ec == std::errc() && ptr == end && !word.empty();
}

bool ParseInt(std::string_view word, int64_t* value) {
  const char* end = word.data() + word.size();
  const auto [ptr, ec] = std::from_chars(word.data(), end, *value);
  return ec == std::errc() && ptr == end && !word.empty();
}

void AppendFloat(float value, std::string* out) {
  if (std::isnan(value)) {
    out->append("nan");
    return;
  }
  char buffer[32];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out->append(buffer, ptr);
}

std::string Quoted(std::string_view text) {
  constexpr size_t kMax = 40;
  std::string out = "'";
  for (size_t i = 0; i < text.size() && i < kMax; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    out += c >= 0x20 && c < 0x7f ? static_cast<char>(c) : '?';
  }
  if (text.size() > kMax) out += "...";
  return out + "'";
}

}  // namespace kg

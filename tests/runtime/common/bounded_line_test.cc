#include "runtime/common/bounded_line.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "runtime/common/error.h"

namespace kg {
namespace {

std::vector<std::string> Lines(const std::string& text, std::size_t max_bytes) {
  std::istringstream in(text);
  std::vector<std::string> lines;
  std::string line;
  while (GetBoundedLine(in, &line, "f.csv", static_cast<int>(lines.size()) + 1, max_bytes))
    lines.push_back(line);
  return lines;
}

TEST(BoundedLine, ReadsLinesAsGetlineDoes) {
  for (const std::string text : {"", "a", "a\n", "a\nbc", "a\n\nbc\n", "\n", "xyz\r\n"}) {
    std::istringstream in(text);
    std::vector<std::string> expected;
    for (std::string l; std::getline(in, l);) expected.push_back(l);
    EXPECT_EQ(Lines(text, 8), expected) << "'" << text << "'";
  }
}

TEST(BoundedLine, ALineAtTheBoundIsRead) {
  EXPECT_EQ(Lines("12345678\nab", 8), (std::vector<std::string>{"12345678", "ab"}));
}

TEST(BoundedLine, ALongerLineIsAnErrorNamingFileAndLine) {
  try {
    Lines("ok\n123456789\n", 8);
    FAIL() << "a 9-byte line was read with a bound of 8";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("f.csv:2: the line is longer than 8 bytes"),
              std::string::npos)
        << e.what();
  }
}

// A file that is one endless line costs the bound, not the file: the reader
// stops after max_bytes + 1 bytes.
TEST(BoundedLine, StopsReadingAtTheBound) {
  std::istringstream in(std::string(1 << 16, 'x'));
  std::string line;
  EXPECT_THROW(GetBoundedLine(in, &line, "f", 1, 100), InputError);
  EXPECT_LE(line.capacity(), 1000u);
  EXPECT_EQ(static_cast<std::size_t>(in.tellg()), 101u);
}

}  // namespace
}  // namespace kg

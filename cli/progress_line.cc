#include "cli/progress_line.h"

#include <unistd.h>

#include <iostream>

namespace kg::cli {

ProgressLine::ProgressLine(double log_period_s)
    : terminal_(::isatty(STDERR_FILENO) != 0), period_s_(log_period_s) {}

ProgressLine::~ProgressLine() { Finish(); }

void ProgressLine::Update(const std::string& text) {
  if (terminal_) {
    std::cerr << '\r' << text;
    if (text.size() < width_) std::cerr << std::string(width_ - text.size(), ' ');
    std::cerr << std::flush;
    width_ = text.size();
    return;
  }
  const auto now = std::chrono::steady_clock::now();
  if (!logged_ || std::chrono::duration<double>(now - last_log_).count() >= period_s_) {
    std::cerr << text << '\n' << std::flush;
    logged_ = true;
    last_log_ = now;
    pending_.clear();
  } else {
    pending_ = text;
  }
}

void ProgressLine::Finish() {
  if (terminal_ && width_ > 0) std::cerr << '\n' << std::flush;
  if (!terminal_ && !pending_.empty()) std::cerr << pending_ << '\n' << std::flush;
  width_ = 0;
  pending_.clear();
  logged_ = false;
}

}  // namespace kg::cli

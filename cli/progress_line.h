#pragma once
// The progress line of a long CLI command, on stderr. On a terminal it is
// redrawn in place; elsewhere (a log file, CI) it becomes one line every
// log_period seconds at most, plus the last state, so that logs do not fill
// with carriage returns.

#include <chrono>
#include <string>

namespace kg::cli {

class ProgressLine {
 public:
  explicit ProgressLine(double log_period_s = 10.0);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  // Shows `text` as the current state.
  void Update(const std::string& text);
  // Ends the line, leaving the last state visible (also done on destruction).
  void Finish();

 private:
  bool terminal_;
  double period_s_;
  std::size_t width_ = 0;  // terminal: characters of the line drawn last
  std::string pending_;    // log: the latest state not written yet
  bool logged_ = false;    // log: a line was written
  std::chrono::steady_clock::time_point last_log_;
};

}  // namespace kg::cli

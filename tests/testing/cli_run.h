#pragma once
// Runs the kgrasp executable of the build tree in a test and captures what it
// printed.

#include <filesystem>
#include <string>

namespace kg::testing {

struct CliResult {
  int exit_code = -1;  // the process's exit status; -1 when it died of a signal
  std::string out;     // what it wrote to stdout
  std::string err;     // what it wrote to stderr
};

// Runs `kgrasp ARGS` through the shell (ARGS may quote), with stdout and
// stderr captured in files under `dir`.
CliResult RunCli(const std::string& args, const std::filesystem::path& dir);

// Runs `kgrasp ARGS` with its stderr merged into stdout: `out` holds both, in
// the order they were written, and `err` is empty.
CliResult RunCliMerged(const std::string& args);

}  // namespace kg::testing

#pragma once
// Git-style subcommands of the kgrasp executables. Each cli/cmd_*.cc file
// registers one command with a static Registrar:
//
//   const kg::cli::Registrar kReg("bundle inspect", "Print what a bundle holds",
//       [](CLI::App& app) -> kg::cli::RunFn {
//         auto opt = std::make_shared<Options>();
//         app.add_option("file", opt->file, "bundle to read")->required();
//         return [opt] { return Run(*opt); };
//       });
//
// Multi-word paths ("learn seds") create the parent groups on demand, with
// their descriptions from the command table (cli/command_table.h). A run
// function returns the process exit code; kg::InputError and
// kg::ArgumentError thrown from it are printed as "kgrasp: error: ..." with
// exit code 1, any other exception as an internal error with exit code 3, a
// usage error exits 2.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace kg::cli {

using RunFn = std::function<int()>;
using SetupFn = std::function<RunFn(CLI::App&)>;

struct Command {
  std::string path;         // e.g. "learn seds"
  std::string description;  // one line for --help
  SetupFn setup;
};

// All commands registered in this executable, in registration order.
std::vector<Command>& Registry();

struct Registrar {
  Registrar(std::string path, std::string description, SetupFn setup);
};

// The exit codes of every kgrasp command (README, "Exit codes").
inline constexpr int kExitSuccess = 0;  // done, and the command's own checks passed
inline constexpr int kExitError = 1;    // bad input, a failed check, or the work failed
inline constexpr int kExitUsage = 2;    // the command line: unknown flag, bad or missing value

// Parses argv against the registered commands and runs the chosen one.
// `placeholders` are top-level names handled by other executables: they are
// listed in --help but never run here. Returns the process exit code: a
// kg::ArgumentError that reaches it (a flag value outside what the command or
// its library accepts) is a usage error, a kg::InputError or any other
// exception an error.
int RunRegisteredCommands(int argc, char** argv, const std::vector<Command>& placeholders = {});

}  // namespace kg::cli

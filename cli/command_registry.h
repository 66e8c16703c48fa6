#pragma once
// Git-style subcommands of the `kgrasp` executable. Each cli/cmd_*.cc file
// registers one command with a static Registrar:
//
//   const kg::cli::Registrar kReg("bundle inspect", "Print what a bundle holds",
//       [](CLI::App& app) -> kg::cli::RunFn {
//         auto opt = std::make_shared<Options>();
//         app.add_option("file", opt->file, "bundle to read")->required();
//         return [opt] { return Run(*opt); };
//       });
//
// Multi-word paths ("learn seds") create the parent groups on demand. A run
// function returns the process exit code; kg::InputError and
// kg::ArgumentError thrown from it are printed as "kgrasp: error: ..." with
// exit code 1.

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace kg::cli {

using RunFn = std::function<int()>;
using SetupFn = std::function<RunFn(CLI::App&)>;

struct Command {
  std::string path;         // e.g. "learn seds"
  std::string description;  // one line for --help
  SetupFn setup;
};

// All registered commands, in registration order.
std::vector<Command>& Registry();

struct Registrar {
  Registrar(std::string path, std::string description, SetupFn setup);
};

// Descriptions of the command groups ("learn", "bench", ...) for --help.
std::string GroupDescription(const std::string& group);

}  // namespace kg::cli

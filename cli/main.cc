// kgrasp: reaching and grasping kitchenware. Git-style subcommands, each in
// its own cli/cmd_*.cc file. This executable runs the lean runtime's commands
// itself and hands every other command line to the helper executable beside
// it that holds that command (cli/command_table.h), so that it starts without
// loading the offline tools, the simulator or the benchmarks.

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "cli/command_registry.h"
#include "cli/command_table.h"

namespace {

// Replaces this process by `program` from this executable's folder, with the
// same arguments. Returns only on failure, with the exit code.
int ExecHelper(const kg::cli::TopLevelCommand& command, char** argv) {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) {
    std::cerr << "kgrasp: error: cannot find this executable's folder: " << ec.message() << "\n";
    return 1;
  }
  const std::filesystem::path helper = self.parent_path() / command.program;
  execv(helper.c_str(), argv);
  std::cerr << "kgrasp: error: the '" << command.name << "' commands are in " << helper.string()
            << ", which cannot be run (" << std::strerror(errno)
            << "); build it with `make build`\n";
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace kg::cli;
  if (argc > 1) {
    const TopLevelCommand* command = FindTopLevelCommand(argv[1]);
    if (command && std::string(command->program) != "kgrasp") return ExecHelper(*command, argv);
  }
  std::vector<Command> placeholders;
  for (const TopLevelCommand& c : TopLevelCommands()) {
    if (std::string(c.program) != "kgrasp")
      placeholders.push_back({c.name, c.description, nullptr});
  }
  return RunRegisteredCommands(argc, argv, placeholders);
}

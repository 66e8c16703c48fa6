#pragma once
// The top-level kgrasp commands and the executable that runs each. `kgrasp`
// itself holds only what the lean runtime needs (detect); the offline tools,
// the simulator and the benchmarks live in helper executables beside it
// (kgrasp-build, kgrasp-learn, kgrasp-sim, kgrasp-bench), to which `kgrasp`
// hands the whole command line, git-style. So `kgrasp detect` and
// `kgrasp --version` load neither NLopt, Ceres, MuJoCo, Embree, assimp,
// OpenCV, VTK nor cairo.

#include <string>
#include <vector>

namespace kg::cli {

struct TopLevelCommand {
  const char* name;         // first word of the command line, e.g. "learn"
  const char* program;      // executable that runs it, e.g. "kgrasp-learn"
  const char* description;  // one line for --help
};

// Every top-level command and group, sorted by name.
const std::vector<TopLevelCommand>& TopLevelCommands();

// The entry named `name`, or nullptr.
const TopLevelCommand* FindTopLevelCommand(const std::string& name);

// The --help line of a top-level command or group; "<name> commands" for a
// name the table does not know.
std::string TopLevelDescription(const std::string& name);

}  // namespace kg::cli

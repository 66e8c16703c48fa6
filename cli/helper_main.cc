// The main of the helper executables kgrasp-build, kgrasp-learn, kgrasp-sim
// and kgrasp-bench: `kgrasp` hands them the command lines of the commands
// they hold (cli/command_table.h); each runs the commands linked into it.

#include "cli/command_registry.h"

int main(int argc, char** argv) { return kg::cli::RunRegisteredCommands(argc, argv); }

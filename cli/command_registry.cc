#include "cli/command_registry.h"

#include <csignal>
#include <iostream>
#include <map>
#include <sstream>

#include "cli/command_table.h"
#include "runtime/bundle/bundle_meta.h"
#include "runtime/common/error.h"

namespace kg::cli {

std::vector<Command>& Registry() {
  static std::vector<Command> commands;
  return commands;
}

Registrar::Registrar(std::string path, std::string description, SetupFn setup) {
  Registry().push_back({std::move(path), std::move(description), std::move(setup)});
}

namespace {

std::vector<std::string> Split(const std::string& path) {
  std::vector<std::string> parts;
  std::istringstream in(path);
  for (std::string w; in >> w;) parts.push_back(w);
  return parts;
}

CLI::App* FindOrAddGroup(CLI::App* parent, const std::string& name) {
  for (CLI::App* sub : parent->get_subcommands([](CLI::App*) { return true; })) {
    if (sub->get_name() == name) return sub;
  }
  CLI::App* g = parent->add_subcommand(name, TopLevelDescription(name));
  g->require_subcommand(1);
  return g;
}

}  // namespace

int RunRegisteredCommands(int argc, char** argv, const std::vector<Command>& placeholders) {
  // Past a file-size limit (ulimit -f) a write fails with EFBIG, which the
  // writers report and clean up after, instead of the signal killing the
  // process with its temporary file left behind.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{
      "kgrasp: reach and grasp kitchenware with a 7-DOF arm and a two-finger gripper.\n"
      "Offline: learn SEDS/CDS reaching, build grasp databases and PPF models, pack bundles.\n"
      "Online: detect objects in a depth camera's cloud, select a grasp, reach, grasp, lift.",
      "kgrasp"};
  app.set_version_flag("--version", std::string("kgrasp ") + kg::kToolVersion);
  app.require_subcommand(1);
  std::map<CLI::App*, RunFn> runs;
  for (const Command& c : Registry()) {
    const auto parts = Split(c.path);
    CLI::App* parent = &app;
    for (size_t i = 0; i + 1 < parts.size(); ++i) parent = FindOrAddGroup(parent, parts[i]);
    CLI::App* leaf = parent->add_subcommand(parts.back(), c.description);
    runs[leaf] = c.setup(*leaf);
  }
  for (const Command& c : placeholders) app.add_subcommand(c.path, c.description);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitSuccess : kExitUsage;
  }
  for (const auto& [sub, run] : runs) {
    if (sub->parsed()) {
      try {
        return run();
      } catch (const kg::InputError& e) {
        std::cerr << "kgrasp: error: " << e.what() << "\n";
        return kExitError;
      } catch (const kg::ArgumentError& e) {
        std::cerr << "kgrasp: usage error: " << e.what() << "\n";
        return kExitUsage;
      } catch (const std::exception& e) {
        std::cerr << "kgrasp: internal error: " << e.what() << "\n";
        return kExitError;
      }
    }
  }
  std::cerr << app.help();
  return kExitUsage;
}

}  // namespace kg::cli

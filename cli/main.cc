// kgrasp: reaching and grasping kitchenware. One executable, git-style
// subcommands; each lives in its own cli/cmd_*.cc file.

#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "cli/command_registry.h"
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

std::string GroupDescription(const std::string& group) {
  static const std::map<std::string, std::string> kGroups = {
      {"bench", "Benchmarks and experiments that print figures (and write JSON/PNG)"},
      {"bundle", "Build and inspect versioned model bundles (HDF5)"},
      {"cds", "Run learned coupled dynamical systems"},
      {"demos", "Generate synthetic demonstrations"},
      {"graspdb", "Build grasp databases from meshes (BADGr boxes, WSG 50, FCL)"},
      {"learn", "Learn dynamical systems from demonstration CSVs (SEDS, CDS) and verify them"},
      {"mesh", "Import and check users' mesh files"},
      {"sim", "Simulated hardware: camera, arm, gripper, MuJoCo world"},
  };
  const auto it = kGroups.find(group);
  return it == kGroups.end() ? group + " commands" : it->second;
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
  CLI::App* g = parent->add_subcommand(name, GroupDescription(name));
  g->require_subcommand(1);
  return g;
}

}  // namespace
}  // namespace kg::cli

int main(int argc, char** argv) {
  using namespace kg::cli;
  CLI::App app{"kgrasp: reach and grasp kitchenware with a 7-DOF arm and a two-finger gripper.\n"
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
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  for (const auto& [sub, run] : runs) {
    if (sub->parsed()) {
      try {
        return run();
      } catch (const kg::InputError& e) {
        std::cerr << "kgrasp: error: " << e.what() << "\n";
        return 1;
      } catch (const kg::ArgumentError& e) {
        std::cerr << "kgrasp: error: " << e.what() << "\n";
        return 1;
      } catch (const std::exception& e) {
        std::cerr << "kgrasp: internal error: " << e.what() << "\n";
        return 3;
      }
    }
  }
  std::cerr << app.help();
  return 2;
}

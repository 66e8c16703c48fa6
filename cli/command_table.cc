#include "cli/command_table.h"

namespace kg::cli {

const std::vector<TopLevelCommand>& TopLevelCommands() {
  static const std::vector<TopLevelCommand> kCommands = {
      {"bench", "kgrasp-bench", "Benchmarks that print figures (and write JSON/PNG)"},
      {"bundle", "kgrasp-build", "Build and inspect versioned model bundles (HDF5)"},
      {"cds", "kgrasp-learn", "Run learned coupled dynamical systems"},
      {"demos", "kgrasp-learn", "Clean recorded demonstrations; generate synthetic ones"},
      {"ds", "kgrasp-learn",
       "Evaluate learned dynamical systems on held-out demos and roll them out"},
      {"detect", "kgrasp",
       "Segment a point cloud and detect object poses with the bundles' PPF models"},
      {"experiment", "kgrasp-bench",
       "Run N randomised simulated grasping episodes and print success rates (95% Wilson "
       "intervals), failure "
       "causes, detection accuracy and time per stage"},
      {"graspdb", "kgrasp-build", "Build grasp databases from meshes (BADGr boxes, WSG 50, FCL)"},
      {"learn", "kgrasp-learn",
       "Learn dynamical systems from demonstration CSVs (SEDS, CDS) and verify them"},
      {"mesh", "kgrasp-build", "Import and check users' mesh files"},
      {"models", "kgrasp-build",
       "Generate the shipped kitchenware (mug, wine_glass, soda_can, tapered_cup, bowl, plate): "
       "closed meshes "
       "and convex pieces as OBJ, optionally one model bundle each"},
      {"run", "kgrasp-sim",
       "Run one simulated grasping episode (perceive, select, reach, close, lift, hold), logging "
       "every stage "
       "with its timing; optionally write the camera view and the trajectory as PNG"},
      {"sim", "kgrasp-sim", "Simulated hardware: camera, arm, gripper, MuJoCo world"},
      {"view", "kgrasp-sim",
       "Write a self-contained 3-D HTML page (three.js, opens offline) of a bundle or of a cloud "
       "with its detections"},
  };
  return kCommands;
}

const TopLevelCommand* FindTopLevelCommand(const std::string& name) {
  for (const TopLevelCommand& c : TopLevelCommands()) {
    if (name == c.name) return &c;
  }
  return nullptr;
}

std::string TopLevelDescription(const std::string& name) {
  const TopLevelCommand* c = FindTopLevelCommand(name);
  return c ? c->description : name + " commands";
}

}  // namespace kg::cli

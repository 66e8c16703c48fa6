#pragma once
// The 3-D page of one model bundle (`kgrasp view BUNDLE.h5`): the object's
// mesh, its convex collision pieces, the BADGr boxes its grasps came from,
// the grasps with the WSG 50 drawn at each (coloured by score, best first,
// a slider over the rank) and the symmetry axis. Everything in the object
// frame O, metres, z up. A detection-only bundle (no /collision, no /grasps)
// shows the PPF model's surface samples instead.

#include <filesystem>
#include <string>

#include "view/view_page.h"

namespace kg::view {

struct BundleViewOptions {
  int shown_grasps = 10;  // grasps the slider starts at (the best ones)
  int max_grasps = 0;     // grasps written into the page, best first (0: all)
  bool IsValid(std::string* error) const;
};

struct BundleView {
  ViewPage page{""};
  std::string object;  // the bundle's object name
  int triangles = 0;   // of the object mesh (0 without /collision)
  int pieces = 0;      // convex collision pieces
  int boxes = 0;       // BADGr boxes
  int grasps = 0;      // grasps drawn
};

// Throws kg::ArgumentError for invalid options, kg::InputError naming the
// file for a bundle the reader refuses or one with nothing to draw (no
// /collision, /grasps nor /ppf section).
BundleView ViewBundle(const std::filesystem::path& bundle, const BundleViewOptions& options = {});

}  // namespace kg::view

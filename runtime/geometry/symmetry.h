#pragma once
// Rotational symmetry of an object about its own z axis.

#include <optional>
#include <string>
#include <string_view>

namespace kg {

enum class Symmetry {
  kNone,         // no symmetry: the full 6-DOF pose is meaningful
  kContinuousZ,  // invariant under any rotation about the object z axis
};

// "none" or "z", as written in bundles and accepted on the command line.
std::string_view ToString(Symmetry s);
std::optional<Symmetry> ParseSymmetry(std::string_view text);

}  // namespace kg

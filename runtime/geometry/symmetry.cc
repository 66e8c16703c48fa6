#include "runtime/geometry/symmetry.h"

namespace kg {

std::string_view ToString(Symmetry s) { return s == Symmetry::kContinuousZ ? "z" : "none"; }

std::optional<Symmetry> ParseSymmetry(std::string_view text) {
  if (text == "z") return Symmetry::kContinuousZ;
  if (text == "none") return Symmetry::kNone;
  return std::nullopt;
}

}  // namespace kg

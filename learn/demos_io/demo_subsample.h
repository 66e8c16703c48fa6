#pragma once
// Training points per demonstration: `points_per_demo` recorded samples of
// every demo, spread uniformly in time or in arc length (the sample nearest
// to each of the uniform marks, first and last always kept). Every demo
// contributes, however long: no global stride.

#include <string>
#include <vector>

#include "learn/demos_io/demo_set.h"

namespace kg {

enum class SubsampleMode {
  kTime,       // uniform in time
  kArcLength,  // uniform in distance travelled (dense where the motion is fast)
};

// "time" or "arc". Parse throws kg::ArgumentError.
const char* ToString(SubsampleMode mode);
SubsampleMode ParseSubsampleMode(const std::string& text);

struct SubsampleOptions {
  SubsampleMode mode = SubsampleMode::kArcLength;
  int points_per_demo = 100;  // >= 2; a demo with fewer samples gives all of them
};

// The subsampled demos (same order and ids). Throws kg::ArgumentError for
// points_per_demo < 2 or an empty demo.
std::vector<Demo> SubsampleDemos(const std::vector<Demo>& demos, const SubsampleOptions& options);

}  // namespace kg

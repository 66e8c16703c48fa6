#pragma once
// Training points per demonstration: up to `points_per_demo` recorded samples
// of every demo, the sample nearest to each of uniform marks in time (every
// ceil(N / points) mean sample intervals from the first sample) or in arc
// length (first and last kept). Every demo contributes, however long: no
// global stride.

#include <string>
#include <vector>

#include "learn/demos_io/demo_set.h"

namespace kg {

enum class SubsampleMode {
  kTime,       // uniform in time, from the first sample
  kArcLength,  // uniform in distance travelled (dense where the motion is fast)
};

// "time" or "arc". Parse throws kg::ArgumentError.
const char* ToString(SubsampleMode mode);
SubsampleMode ParseSubsampleMode(const std::string& text);

struct SubsampleOptions {
  SubsampleMode mode = SubsampleMode::kArcLength;
  // >= 2; a demo with fewer samples gives all of them. 0: automatic,
  // AutomaticPointsPerDemo(number of demos).
  int points_per_demo = 0;
};

// The automatic choice: 100 per demo, fewer when there are more than 200
// demos (20000 in all), never below 10.
int AutomaticPointsPerDemo(int num_demos);

// The subsampled demos (same order and ids). Throws kg::ArgumentError for
// points_per_demo 1 or negative, or an empty demo.
std::vector<Demo> SubsampleDemos(const std::vector<Demo>& demos, const SubsampleOptions& options);

}  // namespace kg

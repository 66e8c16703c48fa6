#pragma once
// Demonstration CSV files. The header names the columns:
//   demo,t,<positions>[,<velocities>][,<extra>]
// Positions are `x`, `x,y` or `x,y,z` (D <= 3) or `x1,...,xD` (1 <= D <= 6);
// the velocity of position column p is `vp` (vx, vy, vz / vx1 ... vxD), given
// for all positions or for none. Columns may come in any order. Rows of one
// demo are contiguous, `demo` is an integer and `t` (s) strictly increases
// within a demo; each demo has at least 3 samples. Without velocity columns
// the positions are differentiated with SmoothDerivative.
//
// Errors throw kg::InputError "<file>:<line>: <what is wrong>".

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "learn/demos_io/demo_set.h"

namespace kg {

enum class TargetFrame {
  kLastSample,  // shift each demo so that its last sample is the origin
  kGiven,       // subtract DemoCsvOptions::target from every position
  kNone,        // keep positions as in the file
};

struct DemoCsvOptions {
  TargetFrame target_frame = TargetFrame::kLastSample;  // how positions are shifted
  Eigen::VectorXd target;                  // (D) for kGiven, in the file's frame and units
  int derivative_half_window = 4;          // smoothing differentiator: samples either side (>= 1)
  std::vector<std::string> extra_columns;  // further columns to accept, kept in Demo::extra

  bool IsValid(std::string* error) const;
};

DemoSet ReadDemoCsv(const std::filesystem::path& file, const DemoCsvOptions& options = {});

// Writes demo,t,positions,velocities,extra with 10 significant digits, via a
// temporary file renamed into place. Throws kg::InputError when the folder
// cannot be written, kg::ArgumentError for inconsistent demos.
void WriteDemoCsv(const std::filesystem::path& file, const DemoSet& demos);

}  // namespace kg

#pragma once
// Demonstrations of a point-to-point motion: per demo, sample times,
// positions and velocities, all in the target frame (the attractor at the
// origin) unless a reader was told otherwise.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace kg {

struct Demo {
  int id = 0;             // the `demo` value in the source file
  int first_line = 0;     // line of the file holding this demo's first sample (1-based)
  Eigen::VectorXd t;      // (N) s, strictly increasing
  Eigen::MatrixXd x;      // (D x N) positions
  Eigen::MatrixXd xdot;   // (D x N) velocities, position units per second
  Eigen::MatrixXd extra;  // (E x N) the extra columns a reader was asked to keep (may be empty)
};

struct DemoSet {
  std::string source;                       // file the demos came from
  std::vector<std::string> position_names;  // (D) column names, e.g. {"x", "y"}
  std::vector<std::string> extra_names;     // (E) extra column names kept
  bool velocities_from_file = false;        // false: differentiated from positions
  std::vector<Demo> demos;

  int dim() const { return static_cast<int>(position_names.size()); }
  int num_samples() const;
};

// The samples of `demos` (every `stride`-th sample of each demo, from its
// first) stacked side by side: X (D x M) positions and Xdot (D x M) velocities.
void StackSamples(const std::vector<Demo>& demos, int stride, Eigen::MatrixXd* X,
                  Eigen::MatrixXd* Xdot);

// The demos whose position in `demos` is listed in `indices` (e.g. {0,1,2,3}).
std::vector<Demo> SelectDemos(const std::vector<Demo>& demos, const std::vector<int>& indices);

}  // namespace kg

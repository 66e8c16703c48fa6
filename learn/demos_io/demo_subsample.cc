#include "learn/demos_io/demo_subsample.h"

#include <algorithm>
#include <cmath>

#include "runtime/common/error.h"

namespace kg {

const char* ToString(SubsampleMode mode) { return mode == SubsampleMode::kTime ? "time" : "arc"; }

SubsampleMode ParseSubsampleMode(const std::string& text) {
  if (text == "time") return SubsampleMode::kTime;
  if (text == "arc") return SubsampleMode::kArcLength;
  throw ArgumentError("expected time or arc, got '" + text + "'");
}

int AutomaticPointsPerDemo(int num_demos) {
  return std::clamp(20000 / std::max(num_demos, 1), 10, 100);
}

std::vector<Demo> SubsampleDemos(const std::vector<Demo>& demos, const SubsampleOptions& options) {
  KG_CHECK_ARG(options.points_per_demo == 0 || options.points_per_demo >= 2,
               "points_per_demo must be 0 (automatic) or >= 2, got ", options.points_per_demo);
  const int P = options.points_per_demo > 0
                    ? options.points_per_demo
                    : AutomaticPointsPerDemo(static_cast<int>(demos.size()));
  std::vector<Demo> out;
  out.reserve(demos.size());
  for (const Demo& d : demos) {
    const int N = static_cast<int>(d.t.size());
    KG_CHECK_ARG(N >= 1 && d.x.cols() == N && d.xdot.cols() == N, "demo ", d.id,
                 " is empty or has inconsistent sizes");
    if (N <= P) {
      out.push_back(d);
      continue;
    }
    Eigen::VectorXd key(N);
    std::vector<double> marks;
    if (options.mode == SubsampleMode::kTime) {
      // Every `stride` mean sample intervals from the first sample: for a
      // uniformly sampled demo, every stride-th sample.
      key = d.t;
      const int stride = (N + P - 1) / P;
      const double step = stride * (d.t(N - 1) - d.t(0)) / (N - 1);
      for (int p = 0; p < P && d.t(0) + p * step <= d.t(N - 1) + 1e-9 * step; ++p) {
        marks.push_back(d.t(0) + p * step);
      }
    } else {
      key(0) = 0;
      for (int i = 1; i < N; ++i) key(i) = key(i - 1) + (d.x.col(i) - d.x.col(i - 1)).norm();
      for (int p = 0; p < P; ++p) marks.push_back(key(N - 1) * p / (P - 1));
    }
    std::vector<int> idx;
    int j = 0;
    for (double mark : marks) {
      while (j + 1 < N && key(j + 1) <= mark) ++j;
      const int best = (j + 1 < N && key(j + 1) - mark < mark - key(j)) ? j + 1 : j;
      if (idx.empty() || best > idx.back()) idx.push_back(best);
    }
    if (options.mode == SubsampleMode::kArcLength && idx.back() != N - 1) idx.push_back(N - 1);
    Demo s;
    s.id = d.id;
    s.first_line = d.first_line;
    const int M = static_cast<int>(idx.size());
    s.t.resize(M);
    s.x.resize(d.x.rows(), M);
    s.xdot.resize(d.x.rows(), M);
    s.extra.resize(d.extra.rows(), d.extra.rows() > 0 ? M : 0);
    for (int k = 0; k < M; ++k) {
      s.t(k) = d.t(idx[k]);
      s.x.col(k) = d.x.col(idx[k]);
      s.xdot.col(k) = d.xdot.col(idx[k]);
      if (d.extra.rows() > 0) s.extra.col(k) = d.extra.col(idx[k]);
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace kg

#include "runtime/ppf/kd_tree.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "runtime/common/error.h"
namespace kg {
namespace {

TEST(KdTree3f, QueriesMatchBruteForce) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<float> u(-0.1f, 0.1f);
  std::normal_distribution<float> g;
  const int n = 3000;
  Eigen::Matrix3Xf p(3, n), nrm(3, n);
  for (int i = 0; i < n; ++i) {
    p.col(i) << u(rng), u(rng), u(rng);
    nrm.col(i) = Eigen::Vector3f(g(rng), g(rng), g(rng)).normalized();
  }
  const KdTree3f tree(p, nrm);
  std::vector<int> got;
  for (int q = 0; q < 300; ++q) {
    const Eigen::Vector3f x(u(rng), u(rng), u(rng));
    const Eigen::Vector3f dir = Eigen::Vector3f(g(rng), g(rng), g(rng)).normalized();
    const float max2 = q % 3 == 0 ? 1e-4f : 1.0f;
    int best = -1, best_c = -1;
    float b2 = max2, c2 = max2;
    std::vector<int> within;
    for (int i = 0; i < n; ++i) {
      const float d2 = (p.col(i) - x).squaredNorm();
      if (d2 <= b2) b2 = d2, best = i;
      if (d2 <= c2 && nrm.col(i).dot(dir) >= 0.5f) c2 = d2, best_c = i;
      if (d2 <= 0.02f * 0.02f) within.push_back(i);
    }
    float d2 = -1;
    EXPECT_EQ(tree.Nearest(x, max2, &d2), best);
    if (best >= 0) {
      EXPECT_FLOAT_EQ(d2, b2);
    }
    EXPECT_EQ(tree.NearestCompatible(x, dir, 0.5f, max2, &d2), best_c);
    got.clear();
    tree.Radius(x, 0.02f, &got);
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, within);
  }
  EXPECT_EQ(KdTree3f().Nearest(Eigen::Vector3f::Zero(), 1.0f, nullptr), -1);
  EXPECT_THROW(KdTree3f(p).NearestCompatible(Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitZ(),
                                             0.0f, 1.0f, nullptr),
               ArgumentError);
}

}  // namespace
}  // namespace kg

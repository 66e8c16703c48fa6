#include "runtime/ppf/kd_tree.h"

#include <algorithm>
#include <numeric>

#include "runtime/common/error.h"

namespace kg {

KdTree3f::KdTree3f(const Eigen::Matrix3Xf& points, int leaf_size)
    : KdTree3f(points, Eigen::Matrix3Xf(3, 0), leaf_size) {}

KdTree3f::KdTree3f(const Eigen::Matrix3Xf& points, const Eigen::Matrix3Xf& normals, int leaf_size) {
  KG_CHECK_ARG(leaf_size >= 1, "leaf_size must be >= 1, got ", leaf_size);
  KG_CHECK_ARG(normals.cols() == 0 || normals.cols() == points.cols(), "normals must have ",
               points.cols(), " columns or none, got ", normals.cols());
  KG_CHECK_ARG(points.allFinite(), "points must be finite");
  index_.resize(points.cols());
  std::iota(index_.begin(), index_.end(), 0);
  points_ = points;
  if (index_.empty()) return;
  nodes_.reserve(2 * index_.size() / leaf_size + 2);
  std::vector<KeyedIndex> scratch(index_.size());
  Build(0, static_cast<int>(index_.size()), leaf_size, scratch);
  Eigen::Matrix3Xf ordered(3, points.cols());
  for (Eigen::Index i = 0; i < points.cols(); ++i) ordered.col(i) = points.col(index_[i]);
  points_ = std::move(ordered);
  if (normals.cols() > 0) {
    normals_.resize(3, normals.cols());
    for (Eigen::Index i = 0; i < normals.cols(); ++i) normals_.col(i) = normals.col(index_[i]);
  }
}

int KdTree3f::Build(int begin, int end, int leaf_size, std::vector<KeyedIndex>& scratch) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.push_back(Node{});
  if (end - begin <= leaf_size) {
    nodes_[id].left = begin;
    nodes_[id].right = end;
    return id;
  }
  Eigen::Vector3f lo = points_.col(index_[begin]), hi = lo;
  for (int i = begin + 1; i < end; ++i) {
    lo = lo.cwiseMin(points_.col(index_[i]));
    hi = hi.cwiseMax(points_.col(index_[i]));
  }
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  const int mid = begin + (end - begin) / 2;
  // The median split on (coordinate, index) pairs: the same comparisons, hence
  // the same order, as on the indices themselves, without the indirection.
  for (int i = begin; i < end; ++i) scratch[i] = KeyedIndex{points_(axis, index_[i]), index_[i]};
  std::nth_element(scratch.begin() + begin, scratch.begin() + mid, scratch.begin() + end,
                   [](const KeyedIndex& a, const KeyedIndex& b) { return a.key < b.key; });
  for (int i = begin; i < end; ++i) index_[i] = scratch[i].index;
  const float split = scratch[mid].key;
  const int left = Build(begin, mid, leaf_size, scratch);
  const int right = Build(mid, end, leaf_size, scratch);
  nodes_[id].axis = axis;
  nodes_[id].split = split;
  nodes_[id].left = left;
  nodes_[id].right = right;
  return id;
}

int KdTree3f::Nearest(const Eigen::Vector3f& q, float max_dist2, float* dist2) const {
  if (nodes_.empty()) return -1;
  float best2 = max_dist2;
  int best = -1;
  NearestIn<false>(0, q, q, 0.0f, &best2, &best);
  if (best < 0) return -1;
  if (dist2) *dist2 = best2;
  return index_[best];
}

int KdTree3f::NearestCompatible(const Eigen::Vector3f& q, const Eigen::Vector3f& normal,
                                float min_cos, float max_dist2, float* dist2) const {
  KG_CHECK_ARG(normals_.cols() == points_.cols(), "the tree has no normals");
  if (nodes_.empty()) return -1;
  float best2 = max_dist2;
  int best = -1;
  NearestIn<true>(0, q, normal, min_cos, &best2, &best);
  if (best < 0) return -1;
  if (dist2) *dist2 = best2;
  return index_[best];
}

template <bool kWithNormal>
void KdTree3f::NearestIn(int node, const Eigen::Vector3f& q, const Eigen::Vector3f& normal,
                         float min_cos, float* best2, int* best) const {
  const Node& n = nodes_[node];
  if (n.axis < 0) {
    for (int i = n.left; i < n.right; ++i) {
      const float d2 = (points_.col(i) - q).squaredNorm();
      if (d2 > *best2) continue;
      if (kWithNormal && normals_.col(i).dot(normal) < min_cos) continue;
      *best2 = d2;
      *best = i;
    }
    return;
  }
  const float diff = q[n.axis] - n.split;
  const int near = diff < 0 ? n.left : n.right;
  const int far = diff < 0 ? n.right : n.left;
  NearestIn<kWithNormal>(near, q, normal, min_cos, best2, best);
  if (diff * diff <= *best2) NearestIn<kWithNormal>(far, q, normal, min_cos, best2, best);
}

void KdTree3f::Radius(const Eigen::Vector3f& q, float radius, std::vector<int>* out) const {
  if (nodes_.empty()) return;
  RadiusIn(0, q, radius * radius, out);
}

void KdTree3f::RadiusIn(int node, const Eigen::Vector3f& q, float r2, std::vector<int>* out) const {
  const Node& n = nodes_[node];
  if (n.axis < 0) {
    for (int i = n.left; i < n.right; ++i) {
      if ((points_.col(i) - q).squaredNorm() <= r2) out->push_back(index_[i]);
    }
    return;
  }
  const float diff = q[n.axis] - n.split;
  if (diff < 0 || diff * diff <= r2) RadiusIn(n.left, q, r2, out);
  if (diff >= 0 || diff * diff <= r2) RadiusIn(n.right, q, r2, out);
}

}  // namespace kg

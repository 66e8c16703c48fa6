#pragma once
// A static 3-D k-d tree over float points (optionally with unit normals):
// nearest neighbour, nearest with a compatible normal, and radius queries,
// used for ICP correspondences, detection scores and scene normals. Queries
// allocate nothing (radius queries append to a caller's vector).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace kg {

class KdTree3f {
 public:
  KdTree3f() = default;
  // Indexes the columns of `points` (3 x N, any frame; copied in tree order)
  // and, when given (3 x N), their unit normals.
  explicit KdTree3f(const Eigen::Matrix3Xf& points, int leaf_size = 8);
  KdTree3f(const Eigen::Matrix3Xf& points, const Eigen::Matrix3Xf& normals, int leaf_size = 8);

  Eigen::Index size() const { return static_cast<Eigen::Index>(index_.size()); }
  bool empty() const { return index_.empty(); }

  // Index of the point nearest to `q` within sqrt(max_dist2), or -1; writes
  // its squared distance to *dist2 when found.
  int Nearest(const Eigen::Vector3f& q, float max_dist2, float* dist2) const;
  // The same among the points whose normal n satisfies n . normal >= min_cos
  // (on a thin wall: the near side, not the other one 2 mm away). Needs the
  // tree to have normals.
  int NearestCompatible(const Eigen::Vector3f& q, const Eigen::Vector3f& normal, float min_cos,
                        float max_dist2, float* dist2) const;
  // Appends the indices of all points within `radius` of `q` to `out`.
  void Radius(const Eigen::Vector3f& q, float radius, std::vector<int>* out) const;

 private:
  struct Node {
    float split = 0;         // splitting coordinate (inner nodes)
    std::int32_t axis = -1;  // 0..2 for inner nodes, -1 for leaves
    std::int32_t left = 0;   // inner: child index; leaf: first point
    std::int32_t right = 0;  // inner: child index; leaf: one past the last point
  };
  struct KeyedIndex {
    float key;  // the point's coordinate on the axis being split
    int index;
  };
  // Builds the subtree of index_[begin, end); `scratch` holds size() elements.
  int Build(int begin, int end, int leaf_size, std::vector<KeyedIndex>& scratch);
  template <bool kWithNormal>
  void NearestIn(int node, const Eigen::Vector3f& q, const Eigen::Vector3f& normal, float min_cos,
                 float* best2, int* best) const;
  void RadiusIn(int node, const Eigen::Vector3f& q, float r2, std::vector<int>* out) const;

  Eigen::Matrix3Xf points_;   // (3 x N) in tree order
  Eigen::Matrix3Xf normals_;  // (3 x N) in tree order, or (3 x 0)
  std::vector<int> index_;    // tree order -> caller's column
  std::vector<Node> nodes_;
};

}  // namespace kg

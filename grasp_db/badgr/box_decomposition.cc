#include "grasp_db/badgr/box_decomposition.h"

#include <algorithm>
#include <queue>

#include "runtime/common/error.h"

namespace kg {
namespace {

Eigen::Matrix3Xd Gather(const Eigen::Matrix3Xd& pts, const std::vector<int>& idx) {
  Eigen::Matrix3Xd out(3, idx.size());
  for (size_t n = 0; n < idx.size(); ++n) out.col(n) = pts.col(idx[n]);
  return out;
}

struct Node {
  OrientedBox box;       // object frame
  std::vector<int> idx;  // indices into the samples
};

}  // namespace

bool BoxDecompositionOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* m) {
    if (error) *error = m;
    return false;
  };
  if (num_points < 8) return fail("num_points must be >= 8");
  if (!(max_gain > 0.0 && max_gain <= 1.0)) return fail("max_gain must be in (0, 1]");
  if (min_points < 1) return fail("min_points must be >= 1");
  if (max_boxes < 1) return fail("max_boxes must be >= 1");
  return cut.IsValid(error) && box.IsValid(error);
}

BoxDecomposition DecomposeIntoBoxes(const TriangleMesh& mesh_O,
                                    const BoxDecompositionOptions& options, std::mt19937& rng) {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "invalid options: ", why);
  return DecomposePoints(SampleSurface(mesh_O, options.num_points, rng).points, options);
}

BoxDecomposition DecomposePoints(const Eigen::Matrix3Xd& points_O,
                                 const BoxDecompositionOptions& options) {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "invalid options: ", why);
  KG_CHECK_ARG(points_O.cols() >= 1 && points_O.allFinite(), "need at least one finite point");

  BoxDecomposition out;
  out.points_O = points_O;
  std::vector<Node> nodes;  // every node ever made; leaves are those not split
  std::vector<char> split;
  Node root;
  root.idx.resize(points_O.cols());
  for (int n = 0; n < static_cast<int>(points_O.cols()); ++n) root.idx[n] = n;
  root.box = MinVolumeBox(points_O, options.box);
  out.root_volume = root.box.volume();
  double total = out.root_volume;
  nodes.push_back(std::move(root));
  split.push_back(0);

  // Smallest box first; ties by creation order for determinism.
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> pending;
  pending.push({nodes[0].box.volume(), 0});
  int leaves = 1;
  while (!pending.empty() && leaves < options.max_boxes && total > 0.0) {
    const int id = pending.top().second;
    pending.pop();
    const OrientedBox box = nodes[id].box;
    const std::vector<int> idx = nodes[id].idx;
    const Eigen::Matrix3Xd q_B = box.X_FB.inverse() * Gather(points_O, idx);

    std::vector<ProjectionCut> cuts;
    for (int k = 0; k < 3; ++k) {
      if (auto c = FindProjectionCut(q_B, box.half_extents, k, options.cut)) cuts.push_back(*c);
    }
    std::stable_sort(cuts.begin(), cuts.end(),
                     [](const auto& a, const auto& b) { return a.cost < b.cost; });
    for (const ProjectionCut& cut : cuts) {
      std::vector<int> left, right;
      for (size_t n = 0; n < idx.size(); ++n)
        (cut.SignedDistance(q_B.col(n)) < 0.0 ? left : right).push_back(idx[n]);
      if (static_cast<int>(left.size()) < options.min_points ||
          static_cast<int>(right.size()) < options.min_points) {
        continue;
      }
      ++out.splits_tried;
      Node a{MinVolumeBox(Gather(points_O, left), options.box), std::move(left)};
      Node b{MinVolumeBox(Gather(points_O, right), options.box), std::move(right)};
      const double after = total - box.volume() + a.box.volume() + b.box.volume();
      if (after / total >= options.max_gain) continue;
      total = after;
      ++out.splits_accepted;
      split[id] = 1;
      ++leaves;
      for (Node* child : {&a, &b}) {
        pending.push({child->box.volume(), static_cast<int>(nodes.size())});
        nodes.push_back(std::move(*child));
        split.push_back(0);
      }
      break;
    }
  }

  out.point_box.assign(points_O.cols(), -1);
  for (size_t id = 0; id < nodes.size(); ++id) {
    if (split[id]) continue;
    const int b = static_cast<int>(out.boxes.size());
    out.boxes.push_back(nodes[id].box);
    for (int n : nodes[id].idx) out.point_box[n] = b;
  }
  out.total_volume = total;
  return out;
}

}  // namespace kg

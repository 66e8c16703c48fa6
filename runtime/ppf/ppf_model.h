#pragma once
// A PPF object model: surflets, the hash table of their discretised pair
// features, and a denser surflet cloud for ICP and scoring. An immutable
// value, built offline (learn/ppf) or read from a bundle (ppf_model_io.h),
// shared between detectors by const reference or shared_ptr<const PpfModel>.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/geometry/symmetry.h"
#include "runtime/ppf/kd_tree.h"
#include "runtime/ppf/ppf_feature.h"
#include "runtime/ppf/ppf_hash_table.h"

namespace kg {

enum class PpfMode {
  kDrost,      // every ordered surflet pair stored with weight 1 (Drost et al. 2010)
  kSymmetric,  // pairs that are z-rotations of a stored pair merged into it (the paper's extension)
};
// "drost" or "symmetric".
std::string_view ToString(PpfMode mode);
std::optional<PpfMode> ParsePpfMode(std::string_view text);

// How the model was built (reported by the builder, stored in the bundle).
struct PpfModelStats {
  std::int64_t pairs_total = 0;   // ordered surflet pairs with a valid key, N (N - 1) at most
  std::int64_t pairs_stored = 0;  // entries in the hash table
  double sampling_step = 0;       // metres between model surflets
  double refine_step = 0;         // metres between refinement surflets
  double d_th = 0;      // symmetric pruning: max translation of the aligning transform, metres
  double alpha_th = 0;  // symmetric pruning: max roll/pitch (tilt of z) of the aligning
                        // rotation, rad
  // 1 - pairs_stored / pairs_total.
  double discarded_fraction() const {
    return pairs_total > 0
               ? 1.0 - static_cast<double>(pairs_stored) / static_cast<double>(pairs_total)
               : 0.0;
  }
};

// Everything a PpfModel is made of, as plain data.
struct PpfModelData {
  std::string name;                     // object name
  Symmetry symmetry = Symmetry::kNone;  // kContinuousZ: symmetric about the object z axis
  PpfMode mode = PpfMode::kDrost;
  double diameter = 0;  // metres: largest distance between two surface points
  PpfQuantisation quantisation;
  Eigen::Matrix3Xf points;       // (3 x N) model surflets, object frame, metres
  Eigen::Matrix3Xf normals;      // (3 x N) unit outward normals, object frame
  Eigen::Matrix3Xf row_points;   // (3 x R) reference point of each accumulator row, object frame
  Eigen::Matrix3Xf row_normals;  // (3 x R) its unit normal (Drost mode: the surflets themselves;
                                 // symmetric mode: surflets rotated about z onto the x-z meridian)
  std::vector<std::uint32_t> keys;     // (K) sorted unique keys
  std::vector<std::uint32_t> offsets;  // (K + 1) entries of keys[s]: [offsets[s], offsets[s + 1])
  std::vector<PpfEntry> entries;       // (E) stored pairs; entry.row indexes the rows
  Eigen::Matrix3Xf refine_points;   // (3 x M) dense surflets for ICP and scoring, object frame, m
  Eigen::Matrix3Xf refine_normals;  // (3 x M) unit outward normals
  PpfModelStats stats;
};

class PpfModel {
 public:
  // Validates and indexes `data`. Throws kg::ArgumentError naming the field
  // for any inconsistency (sizes, index ranges, non-unit normals, a
  // symmetric-mode model of an object without symmetry, ...).
  explicit PpfModel(PpfModelData data);

  const std::string& name() const { return data_.name; }
  Symmetry symmetry() const { return data_.symmetry; }
  PpfMode mode() const { return data_.mode; }
  double diameter() const { return data_.diameter; }
  const PpfQuantisation& quantisation() const { return data_.quantisation; }
  const Eigen::Matrix3Xf& points() const { return data_.points; }
  const Eigen::Matrix3Xf& normals() const { return data_.normals; }
  const Eigen::Matrix3Xf& row_points() const { return data_.row_points; }
  const Eigen::Matrix3Xf& row_normals() const { return data_.row_normals; }
  const PpfHashTable& table() const { return table_; }
  const Eigen::Matrix3Xf& refine_points() const { return data_.refine_points; }
  const Eigen::Matrix3Xf& refine_normals() const { return data_.refine_normals; }
  const KdTree3f& refine_tree() const { return refine_tree_; }
  const PpfModelStats& stats() const { return data_.stats; }
  Eigen::Index num_surflets() const { return data_.points.cols(); }
  int num_rows() const { return static_cast<int>(data_.row_points.cols()); }

  // Local frame of accumulator row r: R_gO (rows n, b1, b2) and its
  // reference point p_O, so that T_gO(p) = R_gO (p - p_O).
  const Eigen::Matrix3f& row_R_gO(int r) const { return row_R_gO_[r]; }
  Eigen::Vector3f row_p_O(int r) const { return data_.row_points.col(r); }

 private:
  PpfModelData data_;  // keys, offsets and entries moved into table_
  PpfHashTable table_;
  std::vector<Eigen::Matrix3f> row_R_gO_;  // (R)
  KdTree3f refine_tree_;
};

}  // namespace kg

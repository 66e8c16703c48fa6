#include "runtime/ppf/ppf_model.h"

#include <cmath>

#include "runtime/common/error.h"

namespace kg {

std::string_view ToString(PpfMode mode) {
  return mode == PpfMode::kSymmetric ? "symmetric" : "drost";
}

std::optional<PpfMode> ParsePpfMode(std::string_view text) {
  if (text == "symmetric") return PpfMode::kSymmetric;
  if (text == "drost") return PpfMode::kDrost;
  return std::nullopt;
}

namespace {

void CheckSurflets(const Eigen::Matrix3Xf& points, const Eigen::Matrix3Xf& normals,
                   const char* what) {
  KG_CHECK_ARG(points.cols() > 0, what, " points must not be empty");
  KG_CHECK_ARG(normals.cols() == points.cols(), what, " normals must have ", points.cols(),
               " columns, got ", normals.cols());
  KG_CHECK_ARG(points.allFinite() && normals.allFinite(), what,
               " points and normals must be finite");
  for (Eigen::Index i = 0; i < normals.cols(); ++i) {
    KG_CHECK_ARG(std::abs(normals.col(i).norm() - 1.0f) < 1e-3f, what, " normal ", i,
                 " is not unit length (norm ", normals.col(i).norm(), ")");
  }
}

}  // namespace

PpfModel::PpfModel(PpfModelData data) : data_(std::move(data)) {
  KG_CHECK_ARG(!data_.name.empty(), "name must not be empty");
  KG_CHECK_ARG(data_.diameter > 0 && std::isfinite(data_.diameter),
               "diameter must be positive, got ", data_.diameter);
  std::string why;
  KG_CHECK_ARG(data_.quantisation.IsValid(&why), "quantisation: ", why);
  KG_CHECK_ARG(data_.mode != PpfMode::kSymmetric || data_.symmetry == Symmetry::kContinuousZ,
               "symmetric mode needs an object symmetric about z (symmetry 'z')");
  CheckSurflets(data_.points, data_.normals, "model");
  CheckSurflets(data_.refine_points, data_.refine_normals, "refine");
  const Eigen::Index n = data_.points.cols();
  KG_CHECK_ARG(n <= 65535, "at most 65535 model surflets, got ", n);
  CheckSurflets(data_.row_points, data_.row_normals, "row");
  for (std::size_t e = 0; e < data_.entries.size(); ++e) {
    KG_CHECK_ARG(data_.entries[e].row < data_.row_points.cols(), "entries[", e,
                 "].row = ", data_.entries[e].row,
                 " is not an accumulator row (R = ", data_.row_points.cols(), ")");
    KG_CHECK_ARG(data_.entries[e].weight >= 1, "entries[", e, "].weight must be >= 1");
  }
  // The arrays move into the table (an entry array with room for the
  // table's padding is not copied again).
  table_ = PpfHashTable(std::move(data_.keys), std::move(data_.offsets), std::move(data_.entries),
                        data_.quantisation.key_space());
  row_R_gO_.reserve(data_.row_normals.cols());
  for (Eigen::Index r = 0; r < data_.row_normals.cols(); ++r)
    row_R_gO_.push_back(AlignNormalToX(data_.row_normals.col(r)));
  refine_tree_ = KdTree3f(data_.refine_points, data_.refine_normals);
}

}  // namespace kg

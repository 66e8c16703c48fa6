#include "learn/ppf/ppf_model_writer.h"

#include "runtime/ppf/ppf_model_io.h"

namespace kg {
namespace {

Eigen::MatrixXf Rows(const Eigen::Matrix3Xf& m) { return m.transpose(); }

template <typename Array>
std::vector<std::int32_t> ToInt32(const Array& v) {
  return std::vector<std::int32_t>(v.begin(), v.end());
}

}  // namespace

void WritePpfModel(h5::Group& g, const PpfModel& model) {
  const PpfQuantisation& q = model.quantisation();
  const PpfModelStats& s = model.stats();
  g.SetAttr("format_version", kPpfFormatVersion);
  g.SetAttr("name", model.name());
  g.SetAttr("symmetry", std::string(ToString(model.symmetry())));
  g.SetAttr("mode", std::string(ToString(model.mode())));
  g.SetAttr("diameter", model.diameter());
  g.SetAttr("distance_step", static_cast<double>(q.distance_step));
  g.SetAttr("num_distance_bins", static_cast<std::int64_t>(q.num_distance_bins));
  g.SetAttr("num_angle_bins", static_cast<std::int64_t>(q.num_angle_bins));
  g.SetAttr("num_alpha_bins", static_cast<std::int64_t>(q.num_alpha_bins));
  g.SetAttr("sampling_step", s.sampling_step);
  g.SetAttr("refine_step", s.refine_step);
  g.SetAttr("d_th", s.d_th);
  g.SetAttr("alpha_th", s.alpha_th);
  g.SetAttr("pairs_total", s.pairs_total);
  g.SetAttr("pairs_stored", s.pairs_stored);
  g.SetAttr("pairs_discarded_fraction", s.discarded_fraction());
  g.WriteMatrix<float>("points", Rows(model.points()));
  g.WriteMatrix<float>("normals", Rows(model.normals()));
  g.WriteMatrix<float>("row_points", Rows(model.row_points()));
  g.WriteMatrix<float>("row_normals", Rows(model.row_normals()));
  const PpfHashTable& table = model.table();
  g.WriteVector<std::int32_t>("keys", ToInt32(table.keys()));
  g.WriteVector<std::int32_t>("offsets", ToInt32(table.offsets()));
  Eigen::MatrixXi entries(static_cast<Eigen::Index>(table.entries().size()), 3);
  for (std::size_t e = 0; e < table.entries().size(); ++e) {
    const PpfEntry& x = table.entries()[e];
    entries.row(static_cast<Eigen::Index>(e)) << static_cast<int>(x.row), x.phi, x.weight;
  }
  g.WriteMatrix<std::int32_t>("entries", entries);
  g.WriteMatrix<float>("refine_points", Rows(model.refine_points()));
  g.WriteMatrix<float>("refine_normals", Rows(model.refine_normals()));
}

}  // namespace kg

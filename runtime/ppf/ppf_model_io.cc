#include "runtime/ppf/ppf_model_io.h"

#include <limits>

#include "runtime/common/error.h"

namespace kg {
namespace {

Eigen::MatrixXf Rows(const Eigen::Matrix3Xf& m) { return m.transpose(); }

template <typename Array>
std::vector<std::int32_t> ToInt32(const Array& v) {
  return std::vector<std::int32_t>(v.begin(), v.end());
}

Eigen::Matrix3Xf ReadSurfletMatrix(const h5::Group& g, const std::string& name, std::int64_t rows) {
  return g.ReadMatrix<float>(name, rows, 3).transpose();
}

std::vector<std::uint32_t> ReadIndexVector(const h5::Group& g, const std::string& name, std::int64_t size) {
  const std::vector<std::int32_t> raw = g.ReadVector<std::int32_t>(name, size);
  std::vector<std::uint32_t> out(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (raw[i] < 0) {
      throw InputError(g.Where(name) + ": element " + std::to_string(i) + " is negative (" + std::to_string(raw[i]) +
                       ")");
    }
    out[i] = static_cast<std::uint32_t>(raw[i]);
  }
  return out;
}

int ReadPositiveInt(const h5::Group& g, const std::string& name) {
  const std::int64_t v = g.GetInt(name);
  if (v < 1 || v > std::numeric_limits<int>::max()) {
    throw InputError(g.Where() + ": attribute " + name + " must be a positive integer, got " + std::to_string(v));
  }
  return static_cast<int>(v);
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

PpfModel ReadPpfModel(const h5::Group& g) {
  const std::int64_t version = g.GetInt("format_version");
  if (version != kPpfFormatVersion) {
    throw InputError(g.Where() + ": unsupported ppf format version " + std::to_string(version) + " (expected " +
                     std::to_string(kPpfFormatVersion) + ")");
  }
  PpfModelData d;
  d.name = g.GetString("name");
  const std::string sym = g.GetString("symmetry");
  const auto symmetry = ParseSymmetry(sym);
  if (!symmetry) throw InputError(g.Where() + ": unknown symmetry '" + sym + "' (expected 'z' or 'none')");
  d.symmetry = *symmetry;
  const std::string mode = g.GetString("mode");
  const auto parsed_mode = ParsePpfMode(mode);
  if (!parsed_mode) throw InputError(g.Where() + ": unknown mode '" + mode + "' (expected 'drost' or 'symmetric')");
  d.mode = *parsed_mode;
  d.diameter = g.GetDouble("diameter");
  d.quantisation.distance_step = static_cast<float>(g.GetDouble("distance_step"));
  d.quantisation.num_distance_bins = ReadPositiveInt(g, "num_distance_bins");
  d.quantisation.num_angle_bins = ReadPositiveInt(g, "num_angle_bins");
  d.quantisation.num_alpha_bins = ReadPositiveInt(g, "num_alpha_bins");
  d.stats.pairs_total = g.GetInt("pairs_total");
  d.stats.sampling_step = g.GetDouble("sampling_step");
  d.stats.refine_step = g.GetDouble("refine_step");
  d.stats.d_th = g.GetDouble("d_th");
  d.stats.alpha_th = g.GetDouble("alpha_th");

  d.points = ReadSurfletMatrix(g, "points", -1);
  d.normals = ReadSurfletMatrix(g, "normals", d.points.cols());
  d.row_points = ReadSurfletMatrix(g, "row_points", -1);
  d.row_normals = ReadSurfletMatrix(g, "row_normals", d.row_points.cols());
  d.keys = ReadIndexVector(g, "keys", -1);
  d.offsets = ReadIndexVector(g, "offsets", static_cast<std::int64_t>(d.keys.size()) + 1);
  const Eigen::MatrixXi entries = g.ReadMatrix<std::int32_t>("entries", -1, 3);
  if (!d.offsets.empty() && d.offsets.back() != entries.rows()) {
    throw InputError(g.Where("offsets") + ": last offset " + std::to_string(d.offsets.back()) +
                     " does not match the " + std::to_string(entries.rows()) + " entries");
  }
  d.entries.resize(entries.rows());
  for (Eigen::Index e = 0; e < entries.rows(); ++e) {
    const int row = entries(e, 0), phi = entries(e, 1), weight = entries(e, 2);
    if (row < 0 || phi < 0 || phi > 65535 || weight < 1 || weight > 65535) {
      throw InputError(g.Where("entries") + ": row " + std::to_string(e) + " = (" + std::to_string(row) + ", " +
                       std::to_string(phi) + ", " + std::to_string(weight) +
                       ") out of range (row >= 0, phi in [0, 65535], weight in [1, 65535])");
    }
    d.entries[e] = PpfEntry{static_cast<std::uint32_t>(row), static_cast<std::uint16_t>(phi),
                            static_cast<std::uint16_t>(weight)};
  }
  d.stats.pairs_stored = static_cast<std::int64_t>(d.entries.size());
  d.refine_points = ReadSurfletMatrix(g, "refine_points", -1);
  d.refine_normals = ReadSurfletMatrix(g, "refine_normals", d.refine_points.cols());
  try {
    return PpfModel(std::move(d));
  } catch (const ArgumentError& e) {
    throw InputError(g.Where() + ": inconsistent PPF model: " + e.what());
  }
}

}  // namespace kg

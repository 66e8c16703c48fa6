#include "runtime/ppf/ppf_model_io.h"

#include <algorithm>
#include <limits>

#include "runtime/common/error.h"

namespace kg {
namespace {

Eigen::MatrixXf Rows(const Eigen::Matrix3Xf& m) { return m.transpose(); }

template <typename Array>
std::vector<std::int32_t> ToInt32(const Array& v) {
  return std::vector<std::int32_t>(v.begin(), v.end());
}

// Rows of a dataset of `info`'s shape (0 for a scalar: the read then rejects it).
std::int64_t RowsOf(const h5::DatasetInfo& info) { return info.shape.empty() ? 0 : info.shape[0]; }

// An (rows x 3) dataset is a (3 x rows) column-major matrix in memory: the
// blocks are copied straight into place.
Eigen::Matrix3Xf ReadSurfletMatrix(const h5::Group& g, const std::string& name, std::int64_t rows) {
  Eigen::Matrix3Xf m(3, rows >= 0 ? rows : RowsOf(g.Info(name)));
  g.ReadRowBlocks<float>(name, m.cols(), 3,
                         [&](std::int64_t first, std::int64_t count, const float* values) {
                           std::copy(values, values + 3 * count, m.data() + 3 * first);
                         });
  return m;
}

std::vector<std::uint32_t> ReadIndexVector(const h5::Group& g, const std::string& name,
                                           std::int64_t size) {
  std::vector<std::uint32_t> out;
  out.reserve(size >= 0 ? size : RowsOf(g.Info(name)));
  g.ReadRowBlocks<std::int32_t>(
      name, size, 0, [&](std::int64_t first, std::int64_t count, const std::int32_t* raw) {
        for (std::int64_t i = 0; i < count; ++i) {
          if (raw[i] < 0) {
            throw InputError(g.Where(name) + ": element " + std::to_string(first + i) +
                             " is negative (" + std::to_string(raw[i]) + ")");
          }
          out.push_back(static_cast<std::uint32_t>(raw[i]));
        }
      });
  return out;
}

// The (E x 3) int32 entries straight into the table's array, with room for
// its padding (PpfHashTable::kEntryPadding) so that the table need not
// reallocate it. Each block is converted without a branch per entry (the
// loop vectorises: 0.7 instead of 2.5 ms for 524k entries) and searched for
// the bad entry only when it holds one.
std::vector<PpfEntry> ReadEntries(const h5::Group& g) {
  std::vector<PpfEntry> entries;
  entries.reserve(RowsOf(g.Info("entries")) + PpfHashTable::kEntryPadding);
  // Row >= 0, phi in [0, 65535], weight in [1, 65535] (unsigned arithmetic:
  // negative values wrap above the bounds).
  const auto bad = [](const std::int32_t* e) {
    return (e[0] < 0) | (static_cast<std::uint32_t>(e[1]) > 65535u) |
           (static_cast<std::uint32_t>(e[2]) - 1u > 65534u);
  };
  g.ReadRowBlocks<std::int32_t>(
      "entries", -1, 3, [&](std::int64_t first, std::int64_t count, const std::int32_t* e) {
        const std::size_t base = entries.size();
        entries.resize(base + count);
        PpfEntry* out = entries.data() + base;
        bool any_bad = false;
        for (std::int64_t k = 0; k < count; ++k) {
          any_bad |= bad(e + 3 * k);
          out[k] = PpfEntry{static_cast<std::uint32_t>(e[3 * k]),
                            static_cast<std::uint16_t>(e[3 * k + 1]),
                            static_cast<std::uint16_t>(e[3 * k + 2])};
        }
        if (!any_bad) return;
        std::int64_t k = 0;
        while (!bad(e + 3 * k)) ++k;
        throw InputError(g.Where("entries") + ": row " + std::to_string(first + k) + " = (" +
                         std::to_string(e[3 * k]) + ", " + std::to_string(e[3 * k + 1]) + ", " +
                         std::to_string(e[3 * k + 2]) +
                         ") out of range (row >= 0, phi in [0, 65535], weight in [1, 65535])");
      });
  return entries;
}

int ReadPositiveInt(const h5::Group& g, const std::string& name) {
  const std::int64_t v = g.GetInt(name);
  if (v < 1 || v > std::numeric_limits<int>::max()) {
    throw InputError(g.Where() + ": attribute " + name + " must be a positive integer, got " +
                     std::to_string(v));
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

PpfModelData ReadPpfModelData(const h5::Group& g) {
  const std::int64_t version = g.GetInt("format_version");
  if (version != kPpfFormatVersion) {
    throw InputError(g.Where() + ": unsupported ppf format version " + std::to_string(version) +
                     " (expected " + std::to_string(kPpfFormatVersion) + ")");
  }
  PpfModelData d;
  d.name = g.GetString("name");
  const std::string sym = g.GetString("symmetry");
  const auto symmetry = ParseSymmetry(sym);
  if (!symmetry)
    throw InputError(g.Where() + ": unknown symmetry '" + sym + "' (expected 'z' or 'none')");
  d.symmetry = *symmetry;
  const std::string mode = g.GetString("mode");
  const auto parsed_mode = ParsePpfMode(mode);
  if (!parsed_mode)
    throw InputError(g.Where() + ": unknown mode '" + mode + "' (expected 'drost' or 'symmetric')");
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
  d.entries = ReadEntries(g);
  if (!d.offsets.empty() && d.offsets.back() != d.entries.size()) {
    throw InputError(g.Where("offsets") + ": last offset " + std::to_string(d.offsets.back()) +
                     " does not match the " + std::to_string(d.entries.size()) + " entries");
  }
  d.stats.pairs_stored = static_cast<std::int64_t>(d.entries.size());
  d.refine_points = ReadSurfletMatrix(g, "refine_points", -1);
  d.refine_normals = ReadSurfletMatrix(g, "refine_normals", d.refine_points.cols());
  return d;
}

PpfModel IndexPpfModel(PpfModelData data, const std::string& where) {
  try {
    return PpfModel(std::move(data));
  } catch (const ArgumentError& e) {
    throw InputError(where + ": inconsistent PPF model: " + e.what());
  }
}

PpfModel ReadPpfModel(const h5::Group& section) {
  return IndexPpfModel(ReadPpfModelData(section), section.Where());
}

}  // namespace kg

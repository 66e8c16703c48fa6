// The offline builder (symmetric pruning, Drost mode), the bundle writer and
// the runtime reader with its validation.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numeric>

#include "learn/ppf/ppf_model_builder.h"
#include "learn/ppf/surflet_sampling.h"
#include "runtime/bundle/bundle_reader.h"
#include "runtime/bundle/bundle_sections.h"
#include "runtime/bundle/bundle_writer.h"
#include "runtime/common/error.h"
#include "runtime/ppf/ppf_model_io.h"
#include "tests/testing/ppf_test_shapes.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

PpfBuildOptions SmallModel() {
  PpfBuildOptions o;
  o.sampling_step_rel = 0.07;
  o.refine_step_rel = 0.03;
  return o;
}

std::int64_t WeightSum(const PpfModel& m) {
  std::int64_t s = 0;
  for (const PpfEntry& e : m.table().entries()) s += e.weight;
  return s;
}

TEST(PpfModelBuilder, MeshDiameterIsTheLargestVertexDistance) {
  const TriangleMesh m = testing::MakeFrustum(0.03, 0.042, 0.10);
  // Opposite points of the top rim and bottom rim: sqrt(0.072^2 + 0.1^2).
  EXPECT_NEAR(MeshDiameter(m), std::hypot(0.072, 0.10), 1e-9);
}

TEST(PpfModelBuilder, SurfletsAreEvenlySpacedWithUnitNormals) {
  const TriangleMesh m = testing::MakeFrustum(0.03, 0.042, 0.10);
  std::mt19937 rng(3);
  const Surflets s = SampleSurfletsEvenly(m, 0.01, 0.5, rng);
  ASSERT_GT(s.size(), 150);
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    EXPECT_NEAR(s.normals.col(i).norm(), 1.0, 1e-9);
    for (Eigen::Index j = i + 1; j < s.size(); ++j) {
      // Two kept surflets closer than the step must have different normals.
      if ((s.points.col(i) - s.points.col(j)).norm() < 0.01) {
        EXPECT_LT(s.normals.col(i).dot(s.normals.col(j)), std::cos(0.5) + 1e-9);
      }
    }
  }
}

TEST(PpfModelBuilder, SymmetricModePrunesAndKeepsTheVoteMass) {
  const TriangleMesh m = testing::MakeFrustum(0.03, 0.042, 0.10);
  PpfBuildOptions o = SmallModel();
  const PpfBuildResult sym = BuildPpfModel(m, Symmetry::kContinuousZ, "frustum", o);
  o.mode = PpfMode::kDrost;
  const PpfBuildResult full = BuildPpfModel(m, Symmetry::kContinuousZ, "frustum", o);
  EXPECT_EQ(sym.summary.mode, PpfMode::kSymmetric);
  EXPECT_EQ(full.summary.mode, PpfMode::kDrost);
  // Same surflets, same pairs considered.
  EXPECT_EQ(sym.summary.pairs_total, full.summary.pairs_total);
  EXPECT_EQ(full.summary.pairs_stored, full.summary.pairs_total);
  EXPECT_GT(sym.summary.discarded_fraction, 0.6);
  EXPECT_EQ(sym.model.stats().pairs_stored,
            static_cast<std::int64_t>(sym.model.table().entries().size()));
  // Every discarded pair adds one to the weight of the pair it repeats.
  EXPECT_EQ(WeightSum(sym.model), sym.summary.pairs_total);
  EXPECT_EQ(WeightSum(full.model), full.summary.pairs_total);
  // Drost rows are the surflets; symmetric rows lie on the x-z meridian and are few.
  EXPECT_EQ(full.model.num_rows(), full.model.num_surflets());
  EXPECT_LT(sym.model.num_rows() * 5, sym.model.num_surflets());
  for (int r = 0; r < sym.model.num_rows(); ++r)
    EXPECT_NEAR(sym.model.row_points()(1, r), 0.0f, 1e-6f);
  // Keys of the two tables are the same set: pruning removes entries, not keys.
  EXPECT_EQ(sym.model.table().keys(), full.model.table().keys());
}

TEST(PpfModelBuilder, ObjectsWithoutSymmetryDefaultToDrostAndRefuseSymmetricMode) {
  const TriangleMesh t = testing::MakeIrregularPrism();
  PpfBuildOptions o = SmallModel();
  const PpfBuildResult r = BuildPpfModel(t, Symmetry::kNone, "prism", o);
  EXPECT_EQ(r.summary.mode, PpfMode::kDrost);
  EXPECT_DOUBLE_EQ(r.summary.discarded_fraction, 0.0);
  o.mode = PpfMode::kSymmetric;
  EXPECT_THROW(BuildPpfModel(t, Symmetry::kNone, "prism", o), ArgumentError);
  o = SmallModel();
  o.d_th_rel = 0;
  EXPECT_THROW(BuildPpfModel(t, Symmetry::kNone, "prism", o), ArgumentError);
  EXPECT_THROW(BuildPpfModel(TriangleMesh{}, Symmetry::kNone, "empty", SmallModel()),
               ArgumentError);
}

TEST(PpfModelBuilder, LargerThresholdsDiscardMore) {
  const TriangleMesh m = testing::MakeFrustum(0.03, 0.042, 0.10);
  PpfBuildOptions o = SmallModel();
  const double base = BuildPpfModel(m, Symmetry::kContinuousZ, "f", o).summary.discarded_fraction;
  o.d_th_rel *= 2;
  o.alpha_th *= 2;
  EXPECT_GT(BuildPpfModel(m, Symmetry::kContinuousZ, "f", o).summary.discarded_fraction, base);
}

class PpfModelIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::FreshTempDir("ppf_model_io");
    const TriangleMesh m = testing::MakeFrustum(0.03, 0.042, 0.10);
    model_ = std::make_unique<PpfModel>(
        BuildPpfModel(m, Symmetry::kContinuousZ, "frustum", SmallModel()).model);
  }
  // Writes a bundle whose ppf section is the model, then `edit` applied.
  std::filesystem::path Write(const std::function<void(h5::Group&)>& edit = nullptr) {
    const auto path = dir_ / "frustum.h5";
    BundleMeta meta;
    meta.name = "frustum";
    meta.symmetry = Symmetry::kContinuousZ;
    BundleWriter w(path, meta);
    h5::Group g = w.CreateSection(kPpfSection);
    WritePpfModel(g, *model_);
    if (edit) edit(g);
    w.Commit();
    return path;
  }
  std::filesystem::path dir_;
  std::unique_ptr<PpfModel> model_;
};

TEST_F(PpfModelIo, RoundTripIsExact) {
  const BundleReader reader(Write());
  const PpfModel back = ReadPpfModel(reader.Section(kPpfSection));
  EXPECT_EQ(back.name(), model_->name());
  EXPECT_EQ(back.symmetry(), model_->symmetry());
  EXPECT_EQ(back.mode(), model_->mode());
  EXPECT_DOUBLE_EQ(back.diameter(), model_->diameter());
  EXPECT_EQ(back.quantisation().num_distance_bins, model_->quantisation().num_distance_bins);
  EXPECT_FLOAT_EQ(back.quantisation().distance_step, model_->quantisation().distance_step);
  EXPECT_EQ(back.points(), model_->points());
  EXPECT_EQ(back.normals(), model_->normals());
  EXPECT_EQ(back.row_points(), model_->row_points());
  EXPECT_EQ(back.refine_points(), model_->refine_points());
  EXPECT_EQ(back.table().keys(), model_->table().keys());
  const auto offsets = [](const PpfModel& m) {
    return std::vector<std::uint32_t>(m.table().offsets().begin(), m.table().offsets().end());
  };
  EXPECT_EQ(offsets(back), offsets(*model_));
  ASSERT_EQ(back.table().entries().size(), model_->table().entries().size());
  for (std::size_t e = 0; e < back.table().entries().size(); ++e) {
    const PpfEntry& a = back.table().entries()[e];
    const PpfEntry& b = model_->table().entries()[e];
    ASSERT_TRUE(a.row == b.row && a.phi == b.phi && a.weight == b.weight) << e;
  }
  EXPECT_EQ(back.stats().pairs_total, model_->stats().pairs_total);
  EXPECT_DOUBLE_EQ(back.stats().discarded_fraction(), model_->stats().discarded_fraction());
}

// The message names the dataset or attribute that is wrong.
void ExpectInputError(const std::filesystem::path& path, const std::string& needle) {
  try {
    const BundleReader reader(path);
    ReadPpfModel(reader.Section(kPpfSection));
    FAIL() << "no error for " << needle;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST_F(PpfModelIo, RejectsCorruptSections) {
  ExpectInputError(Write([](h5::Group& g) { g.SetAttr("format_version", std::int64_t{7}); }),
                   "format version 7");
  ExpectInputError(Write([](h5::Group& g) { g.SetAttr("mode", "fancy"); }), "unknown mode 'fancy'");
  ExpectInputError(Write([](h5::Group& g) { g.SetAttr("symmetry", "x"); }), "unknown symmetry 'x'");
  ExpectInputError(Write([](h5::Group& g) { g.SetAttr("num_angle_bins", std::int64_t{0}); }),
                   "num_angle_bins");
  ExpectInputError(Write([](h5::Group& g) { g.SetAttr("diameter", -1.0); }),
                   "diameter must be positive");
  // A symmetric-mode model declared as an object without symmetry.
  ExpectInputError(Write([](h5::Group& g) { g.SetAttr("symmetry", "none"); }),
                   "symmetric mode needs");
  // A section with the attributes but no datasets.
  const auto path = dir_ / "empty.h5";
  {
    BundleMeta meta;
    meta.name = "frustum";
    BundleWriter w(path, meta);
    h5::Group g = w.CreateSection(kPpfSection);
    const BundleReader good(Write());
    for (const auto& [name, value] : good.Section(kPpfSection).AttributesAsText()) {
      (void)value;
      const h5::Group src = good.Section(kPpfSection);
      if (name == "name" || name == "symmetry" || name == "mode") {
        g.SetAttr(name, src.GetString(name));
      } else if (name == "diameter" || name == "distance_step" || name == "sampling_step" ||
                 name == "refine_step" || name == "d_th" || name == "alpha_th" ||
                 name == "pairs_discarded_fraction") {
        g.SetAttr(name, src.GetDouble(name));
      } else {
        g.SetAttr(name, src.GetInt(name));
      }
    }
    w.Commit();
  }
  ExpectInputError(path, "points: missing dataset");
  ExpectInputError(dir_ / "missing.h5", "missing.h5");
}

// An entry that does not fit the table (a negative row, phi above 65535, a
// weight of 0) is named by its row, in whichever chunk of the dataset it is.
TEST_F(PpfModelIo, RejectsOutOfRangeEntries) {
  const BundleReader good(Write());
  const h5::Group src = good.Section(kPpfSection);
  const Eigen::MatrixXi entries = src.ReadMatrix<std::int32_t>("entries", -1, 3);
  const Eigen::Index last = entries.rows() - 1;
  ASSERT_GT(last, 21845) << "the entries should span more than one chunk";
  struct Edit {
    Eigen::Index row;
    int col, value;
  };
  for (const Edit& edit : {Edit{0, 2, 0}, Edit{last, 1, 65536}, Edit{last / 2, 0, -1}}) {
    const auto path = dir_ / "edited.h5";
    {
      BundleMeta meta;
      meta.name = "frustum";
      meta.symmetry = Symmetry::kContinuousZ;
      BundleWriter w(path, meta);
      h5::Group g = w.CreateSection(kPpfSection);
      for (const auto& [name, value] : src.AttributesAsText()) {
        (void)value;
        if (name == "name" || name == "symmetry" || name == "mode") {
          g.SetAttr(name, src.GetString(name));
        } else if (name == "format_version" || name.rfind("num_", 0) == 0 ||
                   name == "pairs_total" || name == "pairs_stored") {
          g.SetAttr(name, src.GetInt(name));
        } else {
          g.SetAttr(name, src.GetDouble(name));
        }
      }
      for (const char* m :
           {"points", "normals", "row_points", "row_normals", "refine_points", "refine_normals"}) {
        g.WriteMatrix<float>(m, src.ReadMatrix<float>(m));
      }
      for (const char* v : {"keys", "offsets"})
        g.WriteVector<std::int32_t>(v, src.ReadVector<std::int32_t>(v));
      Eigen::MatrixXi bad = entries;
      bad(edit.row, edit.col) = edit.value;
      g.WriteMatrix<std::int32_t>("entries", bad);
      w.Commit();
    }
    ExpectInputError(path, "/ppf/entries: row " + std::to_string(edit.row) + " = (");
  }
}

// The model value type checks what the reader cannot: indices and normals.
TEST(PpfModel, RejectsInconsistentData) {
  PpfModelData d;
  d.name = "tiny";
  d.diameter = 0.1;
  d.quantisation.distance_step = 0.005f;
  d.quantisation.num_distance_bins = 21;
  d.points = Eigen::Matrix3Xf::Random(3, 4) * 0.05f;
  d.normals = Eigen::Matrix3Xf::Zero(3, 4);
  d.normals.row(2).setOnes();
  d.row_points = d.points;
  d.row_normals = d.normals;
  d.keys = {5, 9};
  d.offsets = {0, 1, 3};
  d.entries = {PpfEntry{0, 10, 1}, PpfEntry{1, 20, 2}, PpfEntry{3, 30, 1}};
  d.refine_points = d.points;
  d.refine_normals = d.normals;
  EXPECT_NO_THROW(PpfModel{d});
  PpfModelData bad = d;
  bad.entries[2].row = 4;
  EXPECT_THROW(PpfModel{bad}, ArgumentError);
  bad = d;
  bad.entries[0].weight = 0;
  EXPECT_THROW(PpfModel{bad}, ArgumentError);
  bad = d;
  bad.normals(2, 1) = 2.0f;
  EXPECT_THROW(PpfModel{bad}, ArgumentError);
  bad = d;
  bad.keys = {9, 5};
  EXPECT_THROW(PpfModel{bad}, ArgumentError);
  bad = d;
  bad.mode = PpfMode::kSymmetric;
  EXPECT_THROW(PpfModel{bad}, ArgumentError);
}

}  // namespace
}  // namespace kg

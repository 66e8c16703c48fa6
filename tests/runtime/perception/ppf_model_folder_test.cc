// Loading the PPF models of a bundle folder: file-name order, bundles
// without a ppf section skipped, each model the one ReadPpfModel reads, and
// the errors of a serial load (the first bad file in name order).

#include "runtime/perception/ppf_model_folder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>

#include "learn/ppf/ppf_model_builder.h"
#include "runtime/bundle/bundle_reader.h"
#include "runtime/bundle/bundle_sections.h"
#include "runtime/bundle/bundle_writer.h"
#include "runtime/common/error.h"
#include "runtime/ppf/ppf_model_io.h"
#include "tests/testing/ppf_test_shapes.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

namespace fs = std::filesystem;

class PpfModelFolderTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    PpfBuildOptions o;
    o.sampling_step_rel = 0.08;  // small models keep the test fast
    frustum_ = new PpfModel(
        BuildPpfModel(testing::MakeFrustum(0.03, 0.042, 0.10), Symmetry::kContinuousZ, "frustum", o)
            .model);
    prism_ = new PpfModel(
        BuildPpfModel(testing::MakeIrregularPrism(), Symmetry::kNone, "prism", o).model);
  }
  static void TearDownTestSuite() {
    delete frustum_;
    delete prism_;
  }
  void SetUp() override { dir_ = testing::FreshTempDir("ppf_model_folder"); }

  // Writes <dir>/<file> for object `name`, with `model` as its ppf section
  // (none when null), then `edit` applied to that section.
  void Write(const std::string& file, const std::string& name, const PpfModel* model,
             const std::function<void(h5::Group&)>& edit = nullptr) {
    BundleMeta meta;
    meta.name = name;
    meta.symmetry = model ? model->symmetry() : Symmetry::kNone;
    BundleWriter w(dir_ / file, meta);
    if (model) {
      h5::Group g = w.CreateSection(kPpfSection);
      WritePpfModel(g, *model);
      if (edit) edit(g);
    }
    w.Commit();
  }
  void ExpectInputError(const std::string& needle) {
    try {
      LoadPpfModelFolder(dir_);
      ADD_FAILURE() << "no error, expected one mentioning '" << needle << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  }

  static PpfModel* frustum_;
  static PpfModel* prism_;
  fs::path dir_;
};
PpfModel* PpfModelFolderTest::frustum_ = nullptr;
PpfModel* PpfModelFolderTest::prism_ = nullptr;

void ExpectSameModel(const PpfModel& a, const PpfModel& b) {
  EXPECT_EQ(a.name(), b.name());
  EXPECT_EQ(a.points(), b.points());
  EXPECT_EQ(a.refine_points(), b.refine_points());
  EXPECT_EQ(a.table().keys(), b.table().keys());
  ASSERT_EQ(a.table().entries().size(), b.table().entries().size());
  for (std::size_t e = 0; e < a.table().entries().size(); ++e) {
    const PpfEntry &x = a.table().entries()[e], &y = b.table().entries()[e];
    ASSERT_TRUE(x.row == y.row && x.phi == y.phi && x.weight == y.weight) << e;
  }
  // The padding past the last range reads as weight 0.
  const PpfEntry* end = a.table().entries().end();
  for (std::size_t k = 0; k < PpfHashTable::kEntryPadding; ++k) EXPECT_EQ(end[k].weight, 0) << k;
  float d2 = 0;
  EXPECT_EQ(a.refine_tree().Nearest(a.refine_points().col(3), 1e-6f, &d2), 3);
}

TEST_F(PpfModelFolderTest, LoadsEveryPpfSectionInFileNameOrder) {
  Write("b_prism.h5", "prism", prism_);
  Write("a_frustum.h5", "frustum", frustum_);
  Write("c_no_ppf.h5", "c", nullptr);
  std::ofstream(dir_ / "notes.txt") << "not a bundle";
  const PpfModelFolder folder = LoadPpfModelFolder(dir_);
  ASSERT_EQ(folder.models.size(), 2u);
  ExpectSameModel(*folder.models[0], *frustum_);
  ExpectSameModel(*folder.models[1], *prism_);
  ExpectSameModel(*folder.models[1],
                  ReadPpfModel(BundleReader(dir_ / "b_prism.h5").Section(kPpfSection)));
  EXPECT_EQ(folder.skipped, (std::vector<fs::path>{dir_ / "c_no_ppf.h5"}));
}

TEST_F(PpfModelFolderTest, RejectsAMissingOrEmptyFolder) {
  EXPECT_THROW(LoadPpfModelFolder(dir_ / "missing"), InputError);
  ExpectInputError("no bundle with a ppf section");
  Write("c_no_ppf.h5", "c", nullptr);
  ExpectInputError("no bundle with a ppf section");
}

TEST_F(PpfModelFolderTest, NamesTheFirstBadFile) {
  Write("b_frustum.h5", "frustum", frustum_);
  Write("c_prism.h5", "cup", prism_);  // the model of another object
  ExpectInputError("c_prism.h5: ppf model of 'prism' in the bundle of 'cup'");
  // An inconsistency found while indexing (a key outside the key space),
  // in a file before one that cannot be read: the earlier file is named.
  Write("a_frustum.h5", "frustum", frustum_,
        [](h5::Group& g) { g.SetAttr("num_angle_bins", std::int64_t{2}); });
  ExpectInputError("a_frustum.h5:/ppf: inconsistent PPF model");
  fs::remove(dir_ / "a_frustum.h5");
  Write("a_frustum.h5", "frustum", frustum_,
        [](h5::Group& g) { g.SetAttr("format_version", std::int64_t{7}); });
  ExpectInputError("a_frustum.h5:/ppf: unsupported ppf format version 7");
}

}  // namespace
}  // namespace kg

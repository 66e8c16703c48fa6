#include "runtime/sim_episode/sim_episode.h"

#include <cstdio>

#include <gtest/gtest.h>

#include "learn/bundle_compiler/bundle_compiler.h"
#include "runtime/arm/kuka_lwr4.h"
#include "runtime/pipeline/line_reach.h"
#include "runtime/sim_episode/experiment.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

TEST(GraspEpisodeTest, Mug) {
  const auto dir = testing::FreshTempDir("pipeline_bundles");
  for (const char* name : {"mug"}) {
    const BundleBuildSummary s =
        CompileBundle(BundleSource::Kitchenware(name, testing::SourceDir() / "demos"), {}, dir / (std::string(name) + ".h5"));
    std::printf("%s\n", s.BriefReport().c_str());
  }
  const ModelLibrary library = ModelLibrary::LoadFolder(dir);
  ExperimentOptions opt;
  opt.objects = {"mug"};
  opt.trials = 3;
  const ArmModel arm = KukaLwr4(opt.episode.world.gripper.X_GF().inverse());
  GraspPipeline pipeline(library, arm, opt.scene.X_WB, opt.episode.world.gripper, std::make_unique<LineReach>());
  {
    std::mt19937 rng(5);
    RandomSceneOptions so = opt.scene;
    so.seed = 11;
    SceneObject o;
    o.name = "mug";
    o.geometry = library[0].collision;
    o.symmetry = library[0].symmetry();
    const Scene scene = GenerateRandomScene({o}, so);
    const SimEpisodeResult r = RunSimEpisode(scene, pipeline, opt.episode, rng, [](const StageRecord& s) {
      std::printf("  %s %.1f ms %.2f s: %s\n", ToString(s.state), s.wall_ms, s.clock_s, s.detail.c_str());
    });
    const auto& g = *r.pipeline.grasp;
    std::printf("grasp opening %.4f width %.4f standoff %.3f p_OG %s approach %s closed %.4f terr %.4f axis %.3f\n", g.grasp.opening, g.grasp.width,
                g.standoff, ::testing::PrintToString(g.grasp.X_OG.translation().transpose()).c_str(),
                ::testing::PrintToString(g.grasp.approach_O().transpose()).c_str(), r.pipeline.closed_width, r.translation_error, r.axis_error);
    for (size_t i = 0; i < r.pipeline.trajectory.size(); i += 50) {
      const auto& t = r.pipeline.trajectory[i];
      std::printf("   t %.2f %s p %.3f %.3f %.3f ref %.3f %.3f %.3f w %.4f\n", t.t, ToString(t.state), t.p_WT.x(), t.p_WT.y(), t.p_WT.z(), t.p_WT_ref.x(), t.p_WT_ref.y(), t.p_WT_ref.z(), t.gripper_width);
    }
    std::printf("X_WG %s\n", ::testing::PrintToString(g.X_WG.translation().transpose()).c_str());
  }
  const ExperimentSummary sum = RunExperiment(pipeline, opt, [](int done, int total, const EpisodeRecord& r) {
    std::printf("%d/%d %s %s: %s\n", done, total, r.object.c_str(), r.success ? "ok" : ToString(r.cause), r.detail.c_str());
  });
  std::printf("%s\n", sum.Table().c_str());
}

}  // namespace
}  // namespace kg

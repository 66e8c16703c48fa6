// End-to-end tests of the grasping pipeline in simulation. The shipped
// objects' bundles are built once for the whole binary (in a temp folder).
// The allocation test runs the pipeline on the simulated camera's frame and
// kinematic stand-ins for the arm, gripper and clock (no physics).

#include "runtime/pipeline/grasp_pipeline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <fstream>
#include <memory>

#include "bench/experiment/experiment.h"
#include "learn/bundle_compiler/bundle_compiler.h"
#include "models/kitchenware.h"
#include "runtime/arm/arm_kinematics.h"
#include "runtime/arm/kuka_lwr4.h"
#include "runtime/bundle/bundle_sections.h"
#include "runtime/bundle/bundle_writer.h"
#include "runtime/common/error.h"
#include "runtime/pipeline/cds_reach_generator.h"
#include "runtime/pipeline/line_reach.h"
#include "sim/camera/sim_camera.h"
#include "sim/scene/camera_placement.h"
#include "tests/testing/allocation_counter.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

const BundleCompilerOptions
    kDefaults;  // the compiler's defaults, as `kgrasp bundle build` uses them

// An arm that is where it was last commanded (no dynamics). While measuring,
// it counts the control ticks (CommandPositions calls) and the largest
// number of heap allocations the calling thread made between two of them:
// one pass of the pipeline's control loop.
class KinematicArm : public Arm {
 public:
  KinematicArm(const ArmModel& model, const Pose& X_WB)
      : kinematics_(model), X_WB_(X_WB), q_(model.home) {}
  const JointLimits& limits() const override { return kinematics_.model().limits; }
  JointVector positions() const override { return q_; }
  JointVector velocities() const override { return JointVector::Zero(); }
  CommandStatus CommandPositions(const JointVector& q) override {
    q_ = q;
    if (!measuring_) return CommandStatus::kAccepted;
    const std::size_t now = testing::ThreadAllocations();
    if (counting_) worst_tick_allocations = std::max(worst_tick_allocations, now - last_);
    counting_ = true;  // from the second tick of a measured stretch on
    last_ = now;
    ++ticks;
    return CommandStatus::kAccepted;
  }
  Pose ForwardKinematics(const JointVector& q) const override {
    return X_WB_ * kinematics_.ToolPose(q);
  }

  // Counting on or off; a stretch counts from its second tick on (what
  // happens between two stretches is not a control tick).
  void SetMeasuring(bool on) {
    measuring_ = on;
    if (!on) counting_ = false;
  }
  int ticks = 0;
  std::size_t worst_tick_allocations = 0;

 private:
  ArmKinematics kinematics_;
  Pose X_WB_;
  JointVector q_;
  std::size_t last_ = 0;
  bool measuring_ = false;
  bool counting_ = false;
};

// Fingers that are at once where they were sent; they never hold.
class InstantGripper : public Gripper {
 public:
  explicit InstantGripper(double max_width) : max_width_(max_width), width_(max_width) {}
  void Move(double width, double /*force_limit*/) override {
    width_ = std::clamp(width, 0.0, max_width_);
  }
  double width() const override { return width_; }
  bool holding() const override { return false; }
  double force() const override { return 0.0; }
  double max_width() const override { return max_width_; }

 private:
  double max_width_;
  double width_;
};

class CountingClock : public ControlClock {
 public:
  double Now() const override { return t_; }
  void Advance(double dt) override { t_ += dt; }

 private:
  double t_ = 0.0;
};

class GraspPipelineTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::filesystem::path(testing::FreshTempDir("pipeline_bundles"));
    for (const std::string& name : KitchenwareNames()) {
      const BundleBuildSummary s =
          CompileBundle(BundleSource::Kitchenware(name, testing::SourceDir() / "demos"), kDefaults,
                        *dir_ / (name + ".h5"));
      ASSERT_FALSE(s.cached);
      ASSERT_GT(s.grasps_stored, 0) << name;
    }
    library_ = new ModelLibrary(ModelLibrary::LoadFolder(*dir_));
    const ExperimentOptions ex;
    pipeline_ = new GraspPipeline(*library_, KukaLwr4(ex.episode.world.gripper.X_GF().inverse()),
                                  ex.scene.X_WB, ex.episode.world.gripper,
                                  std::make_unique<CdsReachGenerator>());
  }
  static void TearDownTestSuite() {
    delete pipeline_;
    delete library_;
    std::filesystem::remove_all(*dir_);
    delete dir_;
  }

  // A scene with `name` (or nothing) at `p_xy` on the experiment's table.
  static Scene SceneWith(const std::string& name, const Eigen::Vector2d& p_xy) {
    const ExperimentOptions ex;
    Scene scene;
    scene.table = ex.scene.table;
    scene.X_WB = ex.scene.X_WB;
    scene.X_WC = DefaultCameraPose(scene.table, scene.X_WB);
    scene.seed = 3;
    if (!name.empty()) {
      const ObjectModel& m = (*library_)[library_->Find(name)];
      SceneObject o;
      o.name = name;
      o.X_WO = Translation(Eigen::Vector3d(p_xy.x(), p_xy.y(), scene.table.height));
      o.geometry = *m.collision;
      o.symmetry = m.symmetry();
      scene.objects.push_back(o);
    }
    return scene;
  }

  static std::filesystem::path* dir_;
  static ModelLibrary* library_;
  static GraspPipeline* pipeline_;
};
std::filesystem::path* GraspPipelineTest::dir_ = nullptr;
ModelLibrary* GraspPipelineTest::library_ = nullptr;
GraspPipeline* GraspPipelineTest::pipeline_ = nullptr;

// The paper's reach (CDS) for every object; the line baseline is tested
// below on one. The plate turns in the fingers as it comes up and hangs from
// its rim, so its lift is the LiftRule's swing clearance, not 10 cm.
TEST_F(GraspPipelineTest, OneEpisodePerShippedObjectSucceeds) {
  for (const std::string& name : KitchenwareNames()) {
    ExperimentOptions ex;
    ex.objects = {name};
    ex.trials = 1;
    ex.seed = 1;
    const ExperimentSummary s = RunExperiment(*pipeline_, ex);
    ASSERT_EQ(s.episodes.size(), 1u);
    const EpisodeRecord& e = s.episodes[0];
    EXPECT_TRUE(e.success) << name << ": " << ToString(e.cause) << " -- " << e.detail;
    EXPECT_TRUE(e.detection_correct) << name;
    EXPECT_GT(e.lift_s, 0.0) << name;
    EXPECT_GT(e.hold_s, 1.9) << name;
    if (name == "plate") {
      EXPECT_GT(e.lift_s, 4.0) << "a plate lift of at least 20 cm at 5 cm/s";
    }
  }
}

TEST_F(GraspPipelineTest, TheLineBaselineReachAlsoGraspsTheMug) {
  const ExperimentOptions ex0;
  GraspPipeline line(*library_, KukaLwr4(ex0.episode.world.gripper.X_GF().inverse()),
                     ex0.scene.X_WB, ex0.episode.world.gripper, std::make_unique<LineReach>());
  ExperimentOptions ex;
  ex.objects = {"mug"};
  ex.trials = 1;
  ex.seed = 2;
  const ExperimentSummary s = RunExperiment(line, ex);
  ASSERT_EQ(s.episodes.size(), 1u);
  EXPECT_TRUE(s.episodes[0].success)
      << ToString(s.episodes[0].cause) << " -- " << s.episodes[0].detail;
}

TEST_F(GraspPipelineTest, EveryBundleCarriesStableReachDynamics) {
  for (const ObjectModel& m : library_->models()) {
    std::string why;
    EXPECT_TRUE(IsValid(*m.cds, &why)) << m.name() << ": " << why;
    EXPECT_GT(m.cds->master.num_components(), 0) << m.name();
  }
}

TEST_F(GraspPipelineTest, TheCompilerRejectsMissingOrWrongDemonstrations) {
  const auto dir = testing::FreshTempDir("pipeline_bad_demos");
  auto message = [&](const std::filesystem::path& demos) -> std::string {
    try {
      CompileBundle(BundleSource::Kitchenware("soda_can", demos), kDefaults, dir / "can.h5");
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message(dir / "nowhere").find("nowhere"), std::string::npos);
  EXPECT_NE(message(dir).find("no demonstration CSV"), std::string::npos);  // an empty folder
  {
    std::ofstream f(dir / "flat.csv");
    f << "demo,t,x,y\n0,0,1,1\n0,0.1,0.5,0.5\n0,0.2,0,0\n";
  }
  const std::string flat = message(dir);
  EXPECT_NE(flat.find("flat.csv"), std::string::npos) << flat;
  EXPECT_NE(flat.find("2-D"), std::string::npos) << flat;
  EXPECT_FALSE(std::filesystem::exists(dir / "can.h5"));
  std::filesystem::remove_all(dir);
}

// The soda can of `kgrasp run --random --seed 660026491 --objects soda_can`
// (episode 242 of the 300-episode experiment, seed 1): PPF once scored it
// upside down and proposed no upright pose, and only the turned-over check
// (runtime/perception/cluster_interpretation) saved it. With the noise-aware
// scene normals the detector proposes the upright pose itself; the episode
// must still succeed with the can upright.
TEST_F(GraspPipelineTest, ACanOnceDetectedUpsideDownIsGraspedUpright) {
  const unsigned seed = 660026491;
  const ExperimentOptions ex;
  const Scene scene = RandomReachableScene(*pipeline_, {"soda_can"}, ex, seed);
  std::mt19937 rng(seed);
  const SimEpisodeResult r = RunSimEpisode(scene, *pipeline_, ex.episode, rng);
  ASSERT_FALSE(r.pipeline.stages.empty());
  EXPECT_TRUE(r.success) << ToString(r.cause) << " -- " << r.detail;
  EXPECT_TRUE(r.detection_correct) << r.axis_error << " rad, " << r.translation_error << " m";
  EXPECT_LT(r.axis_error, 0.05);
}

TEST_F(GraspPipelineTest, AnEmptyTableEndsWithNoClusterAndNoMotion) {
  std::mt19937 rng(1);
  const SimEpisodeResult r =
      RunSimEpisode(SceneWith("", {0, 0}), *pipeline_, ExperimentOptions().episode, rng);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.cause, FailureCause::kNoCluster) << r.detail;
  EXPECT_EQ(r.pipeline.cause, FailureCause::kNoCluster);
  EXPECT_FALSE(r.pipeline.arm_moved);
  EXPECT_TRUE(r.pipeline.trajectory.empty());
  ASSERT_EQ(r.pipeline.stages.size(), 1u);
  EXPECT_EQ(r.pipeline.stages[0].state, EpisodeState::kPerceive);
}

TEST_F(GraspPipelineTest, AnObjectOutOfReachEndsWithNoReachableGraspWithoutMoving) {
  std::mt19937 rng(1);
  const SimEpisodeResult r = RunSimEpisode(SceneWith("soda_can", {1.0, 0.1}), *pipeline_,
                                           ExperimentOptions().episode, rng);
  EXPECT_EQ(r.cause, FailureCause::kNoReachableGrasp) << r.detail;
  EXPECT_FALSE(r.pipeline.arm_moved);
  EXPECT_GT(r.pipeline.selection.rejected_ik, 0);
}

// The 1 kHz reach loop (measure, generate, IK, command, record) does not
// allocate. Reach() runs only after perception and selection succeed on a
// camera frame, so the frame is the simulated camera's; the arm, gripper
// and clock are kinematic, so every allocation counted is the pipeline's.
TEST_F(GraspPipelineTest, AReachTickDoesNotAllocate) {
  const ExperimentOptions ex;
  const Scene scene = RandomReachableScene(*pipeline_, {"mug"}, ex, 5);
  SimCamera camera(scene, ex.episode.camera);
  KinematicArm arm(KukaLwr4(ex.episode.world.gripper.X_GF().inverse()), ex.scene.X_WB);
  InstantGripper gripper(ex.episode.world.gripper.max_opening);
  CountingClock clock;
  std::mt19937 rng(5);
  const EpisodeResult r =
      pipeline_->Run(camera, arm, gripper, clock, rng, [&](const StageRecord& s) {
        // On from the end of select (or of the target check before the
        // final approach) to the end of the reach's stretch.
        arm.SetMeasuring((s.state == EpisodeState::kSelect || s.state == EpisodeState::kVerify) &&
                         !s.failed);
      });
  const StageRecord* reach = r.Stage(EpisodeState::kReach);
  ASSERT_NE(reach, nullptr) << r.detail;
  EXPECT_FALSE(reach->failed) << reach->detail;
  EXPECT_GT(arm.ticks, 1000) << reach->detail;
  std::string stages;
  for (const StageRecord& st : r.stages)
    stages += std::string(ToString(st.state)) + ": " + st.detail + "\n";
  EXPECT_EQ(arm.worst_tick_allocations, 0u) << "over " << arm.ticks << " reach ticks\n" << stages;
}

TEST_F(GraspPipelineTest, RebuildingAnUpToDateBundleIsSkipped) {
  const BundleSource src = BundleSource::Kitchenware("mug", testing::SourceDir() / "demos");
  const BundleBuildSummary s = CompileBundle(src, kDefaults, *dir_ / "mug.h5");
  EXPECT_TRUE(s.cached);
  EXPECT_EQ(s.source_hash, library_->models()[library_->Find("mug")].meta.source_hash);
  BundleCompilerOptions other;
  other.seed = 2;
  EXPECT_NE(BundleSourceHash(src, other), s.source_hash);
}

TEST_F(GraspPipelineTest, TheLibraryRefusesBadBundles) {
  const auto dir = testing::FreshTempDir("pipeline_bad_bundles");
  EXPECT_THROW(ModelLibrary::LoadFolder(dir), InputError);  // no bundles at all
  {
    BundleMeta meta;
    meta.name = "mug";
    BundleWriter writer(dir / "mug.h5", meta);  // /meta only: no /ppf, /grasps, /collision
    writer.Commit();
  }
  try {
    ModelLibrary::LoadFolder(dir);
    ADD_FAILURE() << "a bundle without sections was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mug.h5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(kPpfSection), std::string::npos) << e.what();
  }
  std::filesystem::copy_file(*dir_ / "bowl.h5",
                             dir / "plate.h5");  // a bowl's bundle under another name
  EXPECT_THROW(ModelLibrary::LoadFolder(dir, {"plate"}), InputError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace kg

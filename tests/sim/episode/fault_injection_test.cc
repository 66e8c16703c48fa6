// One simulated episode per fault kind, the fault forced (mug, experiment
// seed 1), and the pipeline's answer to each: recovered by a retry, a
// re-perception or a re-plan, or a safe stop with its cause. The mug's
// bundle is built once per test binary run (in a temp folder).

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "bench/experiment/experiment.h"
#include "learn/bundle_compiler/bundle_compiler.h"
#include "runtime/arm/kuka_lwr4.h"
#include "runtime/pipeline/cds_reach_generator.h"
#include "sim/episode/live_camera.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

class FaultInjectionTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::filesystem::path(testing::FreshTempDir("fault_bundles"));
    CompileBundle(BundleSource::Kitchenware("mug", testing::SourceDir() / "demos"),
                  BundleCompilerOptions(), *dir_ / "mug.h5");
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

  // Episode 0 of `kgrasp experiment --objects mug --seed 1 --faults KIND:1`.
  static EpisodeRecord Forced(FaultKind kind, const FaultOptions& fault_options = {}) {
    ExperimentOptions ex;
    ex.objects = {"mug"};
    ex.trials = 1;
    ex.seed = 1;
    ex.faults.rates = {{kind, 1.0}};
    ex.episode.fault_options = fault_options;
    const ExperimentSummary s = RunExperiment(*pipeline_, ex);
    EXPECT_EQ(s.episodes.size(), 1u);
    return s.episodes.at(0);
  }

  static bool Fired(const EpisodeRecord& e, FaultKind kind) {
    return std::find(e.faults_fired.begin(), e.faults_fired.end(), kind) != e.faults_fired.end();
  }

  // Every episode, whatever its fault: no safety invariant broken, the arm at rest at the end.
  static void ExpectSafe(const EpisodeRecord& e) {
    EXPECT_EQ(e.safety.total(), 0) << e.safety.first;
    EXPECT_GT(e.safety.checks, 0);
    EXPECT_TRUE(e.ended_at_rest);
  }

  static std::filesystem::path* dir_;
  static ModelLibrary* library_;
  static GraspPipeline* pipeline_;
};
std::filesystem::path* FaultInjectionTest::dir_ = nullptr;
ModelLibrary* FaultInjectionTest::library_ = nullptr;
GraspPipeline* FaultInjectionTest::pipeline_ = nullptr;

TEST_F(FaultInjectionTest, ADroppedFrameIsCapturedAgain) {
  const EpisodeRecord e = Forced(FaultKind::kDroppedFrame);
  EXPECT_TRUE(Fired(e, FaultKind::kDroppedFrame));
  EXPECT_TRUE(e.success) << ToString(e.cause) << " -- " << e.detail;
  EXPECT_EQ(e.frames_retried, 1);
  EXPECT_NE(e.stages.at(0).detail.find("frame 1 dropped"), std::string::npos) << e.stages[0].detail;
  ExpectSafe(e);
}

TEST_F(FaultInjectionTest, AFrameWithoutReturnsIsCapturedAgain) {
  const EpisodeRecord e = Forced(FaultKind::kNanFrame);
  EXPECT_TRUE(Fired(e, FaultKind::kNanFrame));
  EXPECT_TRUE(e.success) << ToString(e.cause) << " -- " << e.detail;
  EXPECT_EQ(e.frames_retried, 1);
  EXPECT_NE(e.stages.at(0).detail.find("no returns"), std::string::npos) << e.stages[0].detail;
  ExpectSafe(e);
}

TEST_F(FaultInjectionTest, AFrameMissingHalfItsRowsIsCapturedAgain) {
  const EpisodeRecord e = Forced(FaultKind::kHalfFrame);
  EXPECT_TRUE(Fired(e, FaultKind::kHalfFrame));
  EXPECT_TRUE(e.success) << ToString(e.cause) << " -- " << e.detail;
  EXPECT_EQ(e.frames_retried, 1);
  EXPECT_NE(e.stages.at(0).detail.find("pixels missing"), std::string::npos) << e.stages[0].detail;
  ExpectSafe(e);
}

TEST_F(FaultInjectionTest, APushedObjectIsSeenBeforeTheFinalApproachAndTheGraspReplanned) {
  const EpisodeRecord e = Forced(FaultKind::kObjectPushed);
  EXPECT_TRUE(Fired(e, FaultKind::kObjectPushed));
  EXPECT_TRUE(e.success) << ToString(e.cause) << " -- " << e.detail;
  EXPECT_EQ(e.target_checks, 1);
  EXPECT_EQ(e.replans, 1);
  EXPECT_TRUE(e.detection_correct) << "judged where the mug was when it was seen again";
  ExpectSafe(e);
}

TEST_F(FaultInjectionTest, FingersClosingOnNothingAreOpenedAndTheGraspTriedAgain) {
  const EpisodeRecord e = Forced(FaultKind::kClosedOnNothing);
  EXPECT_TRUE(Fired(e, FaultKind::kClosedOnNothing));
  EXPECT_TRUE(e.success) << ToString(e.cause) << " -- " << e.detail;
  EXPECT_EQ(e.attempts, 2);
  const auto close = std::find_if(e.stages.begin(), e.stages.end(), [](const StageRecord& s) {
    return s.state == EpisodeState::kClose;
  });
  ASSERT_NE(close, e.stages.end());
  EXPECT_TRUE(close->failed);
  EXPECT_NE(close->detail.find("closed on nothing"), std::string::npos) << close->detail;
  ExpectSafe(e);
}

TEST_F(FaultInjectionTest, ASlipDuringTheLiftIsNoticedAndTheObjectGraspedAgain) {
  const EpisodeRecord e = Forced(FaultKind::kLiftSlip);
  EXPECT_TRUE(Fired(e, FaultKind::kLiftSlip));
  EXPECT_TRUE(e.success) << ToString(e.cause) << " -- " << e.detail;
  EXPECT_EQ(e.attempts, 2);
  EXPECT_TRUE(std::any_of(e.stages.begin(), e.stages.end(), [](const StageRecord& s) {
    return s.failed && (s.state == EpisodeState::kLift || s.state == EpisodeState::kHold);
  }));
  ExpectSafe(e);
}

TEST_F(FaultInjectionTest, RefusedArmCommandsAreSentAgain) {
  const EpisodeRecord e = Forced(FaultKind::kCommandRefused);
  EXPECT_TRUE(Fired(e, FaultKind::kCommandRefused));
  EXPECT_TRUE(e.success) << ToString(e.cause) << " -- " << e.detail;
  EXPECT_GT(e.commands_refused, 0);
  EXPECT_EQ(e.attempts, 1);
  ExpectSafe(e);
}

TEST_F(FaultInjectionTest, AnArmThatKeepsRefusingEndsTheEpisodeInASafeStop) {
  FaultOptions o;
  o.refusal_duration_min = o.refusal_duration_max = 2.0;  // beyond the pipeline's 0.5 s
  const EpisodeRecord e = Forced(FaultKind::kCommandRefused, o);
  EXPECT_FALSE(e.success);
  EXPECT_EQ(e.cause, FailureCause::kArmRefused) << e.detail;
  EXPECT_GT(e.commands_refused, 400);
  ExpectSafe(e);
}

// A camera that never delivers a frame: three tries, then "no usable frame",
// and the arm never moves.
class DeadCamera : public Camera {
 public:
  const CameraIntrinsics& intrinsics() const override { return intrinsics_; }
  Pose pose() const override { return Pose::Identity(); }
  void Capture(PointCloud& cloud_C) override {
    cloud_C = PointCloud();
    ++captures;
  }
  int captures = 0;

 private:
  CameraIntrinsics intrinsics_;
};

TEST_F(FaultInjectionTest, ACameraThatDeliversNothingEndsTheEpisodeWithoutMotion) {
  const ExperimentOptions ex;
  const Scene scene = RandomReachableScene(*pipeline_, {"mug"}, ex, 1);
  SimWorld world(scene, KukaLwr4(ex.episode.world.gripper.X_GF().inverse()), ex.episode.world);
  SimClock clock(world);
  DeadCamera camera;
  std::mt19937 rng(1);
  const EpisodeResult r = pipeline_->Run(camera, world.arm(), world.gripper(), clock, rng);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.cause, FailureCause::kSensorFailure) << r.detail;
  EXPECT_EQ(camera.captures, pipeline_->options().max_capture_attempts);
  EXPECT_EQ(r.frames_retried, camera.captures);
  EXPECT_FALSE(r.arm_moved);
}

}  // namespace
}  // namespace kg

// The per-frame hand pipeline: filters, mapping and gestures together, hand loss, refused
// frames, counters and configuration.
#include "shared/hand/hand_pipeline.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/shared/hand/synthetic_hand.h"

namespace handpick::hand {
namespace {

using testing::FrameAt;
using ::testing::HasSubstr;
using testing::PalmDownHand;
using Vec = Eigen::Vector3d;

class HandPipelineTest : public ::testing::Test {
 protected:
  HandPipelineTest() { config_ = config::LoadOperatorConfig(std::nullopt).hand(); }

  const HandPipelineOutput& Step(std::optional<HandState> hand) {
    return StepAt(now_us_ += 10'000, std::move(hand));
  }
  const HandPipelineOutput& StepAt(std::int64_t t_us, std::optional<HandState> hand) {
    pipeline_->Process(FrameAt(t_us, std::move(hand), ++frame_id_), &out_);
    return out_;
  }
  void Build() { pipeline_ = std::make_unique<HandPipeline>(config_); }

  config::HandPipelineConfig config_;
  std::unique_ptr<HandPipeline> pipeline_ = std::make_unique<HandPipeline>(config_);
  HandPipelineOutput out_;
  std::int64_t now_us_ = 5'000'000;
  std::int64_t frame_id_ = 0;
};

TEST_F(HandPipelineTest, BuiltInDefaultsMapAHandAtTheBoxCentreToTheWorkspaceMiddle) {
  Build();
  const auto& out = Step(PalmDownHand(Vec(0, 200, 0)));
  EXPECT_EQ(out.status, FrameStatus::kHand);
  EXPECT_EQ(out.frame_id, frame_id_);
  EXPECT_EQ(out.timestamp_us, now_us_);
  ASSERT_TRUE(out.target.has_value());
  EXPECT_TRUE(out.target->position_m.isApprox(Vec(0, 0.34, 0.09), 1e-9));
  EXPECT_TRUE(out.filtered_palm_mm->isApprox(Vec(0, 200, 0)));
  EXPECT_EQ(out.counters.frames, 1u);
  EXPECT_EQ(out.counters.hand_frames, 1u);
}

TEST_F(HandPipelineTest, NoHandMeansNoTargetAndReentryDoesNotDragFromTheOldPosition) {
  Build();
  for (int i = 0; i < 30; ++i) Step(PalmDownHand(Vec(-100, 150, 90)));
  const auto& gone = Step(std::nullopt);
  EXPECT_EQ(gone.status, FrameStatus::kNoHand);
  EXPECT_FALSE(gone.target.has_value());
  EXPECT_FALSE(gone.filtered_palm_mm.has_value());
  EXPECT_EQ(gone.counters.hand_losses, 1u);
  const auto& back = Step(PalmDownHand(Vec(80, 250, -60)));
  EXPECT_TRUE(back.filtered_palm_mm->isApprox(Vec(80, 250, -60)));
}

TEST_F(HandPipelineTest, NewHandIdOrLongSilenceRestartsTheFilters) {
  Build();
  for (int i = 0; i < 30; ++i) Step(PalmDownHand(Vec(-100, 150, 90), 0, 1));
  EXPECT_TRUE(
      Step(PalmDownHand(Vec(60, 220, 10), 0, 2)).filtered_palm_mm->isApprox(Vec(60, 220, 10)));
  EXPECT_EQ(out_.counters.hand_losses, 1u);
  for (int i = 0; i < 30; ++i) Step(PalmDownHand(Vec(60, 220, 10), 0, 2));
  now_us_ += 300'000;  // longer than max_gap_ms = 250
  EXPECT_TRUE(
      Step(PalmDownHand(Vec(-20, 180, 0), 0, 2)).filtered_palm_mm->isApprox(Vec(-20, 180, 0)));
  EXPECT_EQ(out_.counters.hand_losses, 2u);
}

TEST_F(HandPipelineTest, StaleFramesAreSkippedAndNaNPalmsRejectedWhileTheTargetHolds) {
  Build();
  Step(PalmDownHand(Vec(10, 200, 0)));
  const Vec target = out_.target->position_m;
  const auto& stale = StepAt(now_us_, PalmDownHand(Vec(100, 100, 100)));
  EXPECT_EQ(stale.status, FrameStatus::kSkippedStale);
  EXPECT_EQ(stale.target->position_m, target);
  HandState broken = PalmDownHand(Vec(10, 200, 0));
  broken.palm_position_mm.y() = std::numeric_limits<double>::quiet_NaN();
  const auto& rejected = Step(broken);
  EXPECT_EQ(rejected.status, FrameStatus::kRejectedNotFinite);
  EXPECT_EQ(rejected.target->position_m, target);
  EXPECT_TRUE(rejected.filtered_palm_mm->allFinite());
  EXPECT_EQ(rejected.counters.skipped_frames, 1u);
  EXPECT_EQ(rejected.counters.error_frames, 1u);
  EXPECT_EQ(rejected.counters.frames, 3u);
}

TEST_F(HandPipelineTest, FlagsClampedAxesOutsideTheBox) {
  Build();
  const auto& out = Step(PalmDownHand(Vec(0, 400, 0)));
  EXPECT_TRUE(out.target->clamped.y);
  EXPECT_FALSE(out.target->clamped.x || out.target->clamped.z);
  EXPECT_NEAR(out.target->position_m.z(), 0.27, 1e-12);
}

TEST_F(HandPipelineTest, DoubleTapEmitsHarvestTriggerInTheCompletingFrame) {
  Build();
  for (int i = 0; i < 30; ++i) Step(PalmDownHand(Vec(0, 200, 0)));
  int harvests = 0;
  for (int tap = 0; tap < 2; ++tap) {
    // 60 ms down and up, 200 ms onset to onset (faster is under min_double_tap_interval_ms).
    for (const double dip : {5.0, 10.0, 15.0, 10.0, 4.0, 0.0, 0.0, 0.0, 0.0, 0.0,
                             0.0, 0.0,  0.0,  0.0,  0.0, 0.0, 0.0, 0.0, 0.0, 0.0}) {
      const auto& out = Step(PalmDownHand(Vec(0, 200, 0), dip));
      if (out.events.Contains(GestureType::kHarvestTrigger)) {
        ++harvests;
        EXPECT_EQ(dip, 4.0) << "emitted when the second tap's fingertip came back";
        EXPECT_TRUE(out.events.Contains(GestureType::kDoubleTap));
        EXPECT_EQ(out.events[0].timestamp_us, now_us_);
      }
    }
  }
  EXPECT_EQ(harvests, 1);
  EXPECT_TRUE(Step(PalmDownHand(Vec(0, 200, 0))).events.empty()) << "events last one frame";
}

TEST_F(HandPipelineTest, InvalidConfigurationListsEveryIssue) {
  config_.mutable_filters()->set_order("one_euro,median");
  config_.mutable_mapping()->mutable_workspace()->set_min_radius_m(0.6);
  config_.mutable_gestures()->set_min_double_tap_interval_ms(600);
  EXPECT_EQ(ValidateHandPipelineConfig(config_).size(), 3u);
  try {
    Build();
    FAIL() << "an invalid pipeline was built";
  } catch (const config::ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("hand.filters.order"));
    EXPECT_THAT(e.what(), HasSubstr("hand.mapping.workspace.min_radius_m"));
    EXPECT_THAT(e.what(), HasSubstr("hand.gestures.min_double_tap_interval_ms"));
  }
}

}  // namespace
}  // namespace handpick::hand

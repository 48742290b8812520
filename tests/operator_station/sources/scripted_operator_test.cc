// The scripted operator: determinism by seed, minimum-jerk reaches with Fitts-like durations,
// noise and tremor of the configured sizes, two taps per fruit, hand loss, frame timing.
#include "operator_station/sources/scripted_operator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace handpick::sources {
namespace {

constexpr auto kWait = std::chrono::seconds(1);

ScriptedOperatorOptions Fast(std::uint64_t seed) {
  ScriptedOperatorOptions options;
  options.seed = seed;
  options.realtime = false;
  return options;
}

struct ScriptRun {
  std::vector<hand::HandFrame> frames;
  std::vector<ScriptedTruth> truths;
};

// Every frame of one pass of the script.
ScriptRun RunAll(ScriptedOperator& op) {
  ScriptRun run;
  hand::HandFrame frame;
  while (op.Next(&frame, kWait) == SourceStatus::kFrame) {
    run.frames.push_back(frame);
    run.truths.push_back(op.truth());
  }
  return run;
}

std::vector<ScriptedEvent> EventsOf(const ScriptedOperator& op, ScriptedEventKind kind) {
  std::vector<ScriptedEvent> out;
  std::copy_if(op.events().begin(), op.events().end(), std::back_inserter(out),
               [&](const ScriptedEvent& e) { return e.kind == kind; });
  return out;
}

bool SameFrame(const hand::HandFrame& a, const hand::HandFrame& b) {
  if (a.timestamp_us != b.timestamp_us || a.hand.has_value() != b.hand.has_value()) return false;
  return !a.hand || (a.hand->palm_position_mm == b.hand->palm_position_mm &&
                     a.hand->fingers[1].tip_position_mm == b.hand->fingers[1].tip_position_mm);
}

TEST(ScriptedOperatorTest, SameSeedGivesTheSameFramesAndAnotherSeedDoesNot) {
  ScriptedOperator a(Fast(7));
  ScriptedOperator b(Fast(7));
  ScriptedOperator c(Fast(8));
  const ScriptRun run_a = RunAll(a);
  const ScriptRun run_b = RunAll(b);
  const ScriptRun run_c = RunAll(c);
  ASSERT_EQ(run_a.frames.size(), run_b.frames.size());
  for (std::size_t i = 0; i < run_a.frames.size(); ++i) {
    ASSERT_TRUE(SameFrame(run_a.frames[i], run_b.frames[i])) << "frame " << i;
  }
  EXPECT_EQ(a.fruits_mm(), b.fruits_mm());
  EXPECT_NE(a.fruits_mm(), c.fruits_mm());
  const std::size_t n = std::min(run_a.frames.size(), run_c.frames.size());
  int different = 0;
  for (std::size_t i = 0; i < n; ++i)
    different += SameFrame(run_a.frames[i], run_c.frames[i]) ? 0 : 1;
  EXPECT_GT(different, static_cast<int>(n) / 2);
}

TEST(ScriptedOperatorTest, MinimumJerkProfileHasZeroVelocityAtTheEndsAndPeakInTheMiddle) {
  EXPECT_DOUBLE_EQ(MinimumJerk(0), 0);
  EXPECT_DOUBLE_EQ(MinimumJerk(1), 1);
  EXPECT_DOUBLE_EQ(MinimumJerk(0.5), 0.5);
  const double h = 1e-6;
  EXPECT_NEAR((MinimumJerk(h) - MinimumJerk(0)) / h, 0, 1e-4);
  EXPECT_NEAR((MinimumJerk(1) - MinimumJerk(1 - h)) / h, 0, 1e-4);
  EXPECT_NEAR((MinimumJerk(0.5 + h) - MinimumJerk(0.5 - h)) / (2 * h), 1.875, 1e-6);
}

TEST(ScriptedOperatorTest, EveryReachStartsAndEndsStillWithItsPeakSpeedInTheMiddle) {
  ScriptedOperator op(Fast(3));
  const ScriptRun run = RunAll(op);
  for (const ScriptedEvent& reach : EventsOf(op, ScriptedEventKind::kReach)) {
    double peak_speed = 0;
    double peak_at = 0;
    double first_speed = -1;
    double last_speed = 0;
    for (std::size_t i = 1; i < run.truths.size(); ++i) {
      const auto t = run.truths[i].script_time_us;
      if (t <= reach.start_us || t > reach.end_us) continue;
      const double dt_s = static_cast<double>(t - run.truths[i - 1].script_time_us) * 1e-6;
      const double speed =
          (run.truths[i].palm_position_mm - run.truths[i - 1].palm_position_mm).norm() / dt_s;
      if (first_speed < 0) first_speed = speed;
      last_speed = speed;
      if (speed > peak_speed) {
        peak_speed = speed;
        peak_at = static_cast<double>(t - reach.start_us) /
                  static_cast<double>(reach.end_us - reach.start_us);
      }
    }
    ASSERT_GT(peak_speed, 0) << "fruit " << reach.fruit_index;
    EXPECT_LT(first_speed, 0.05 * peak_speed) << "fruit " << reach.fruit_index;
    EXPECT_LT(last_speed, 0.05 * peak_speed) << "fruit " << reach.fruit_index;
    EXPECT_NEAR(peak_at, 0.5, 0.06) << "fruit " << reach.fruit_index;
  }
}

TEST(ScriptedOperatorTest, ReachDurationsFollowFittsLaw) {
  ScriptedOperatorOptions options = Fast(4);
  ScriptedOperator op(options);
  Eigen::Vector3d from = options.region_center_mm;
  for (const ScriptedEvent& reach : EventsOf(op, ScriptedEventKind::kReach)) {
    const Eigen::Vector3d& to = op.fruits_mm()[static_cast<std::size_t>(reach.fruit_index)];
    const double expected_s = options.fitts_intercept_s +
                              options.fitts_slope_s_per_bit *
                                  std::log2((to - from).norm() / options.fitts_target_width_mm + 1);
    EXPECT_NEAR(static_cast<double>(reach.end_us - reach.start_us) * 1e-6, expected_s, 1e-6);
    from = to;
  }
}

TEST(ScriptedOperatorTest, TwoTapsPerFruitOfTheConfiguredDepthDurationAndGap) {
  ScriptedOperatorOptions options = Fast(5);
  options.fruit_count = 9;
  ScriptedOperator op(options);
  const ScriptRun run = RunAll(op);
  const auto taps = EventsOf(op, ScriptedEventKind::kTap);
  const auto doubles = EventsOf(op, ScriptedEventKind::kDoubleTap);
  ASSERT_EQ(op.fruits_mm().size(), 9u);
  ASSERT_EQ(taps.size(), 2 * op.fruits_mm().size());
  ASSERT_EQ(doubles.size(), op.fruits_mm().size());
  for (std::size_t i = 0; i < taps.size(); i += 2) {
    for (const ScriptedEvent& tap : {taps[i], taps[i + 1]}) {
      EXPECT_GE(tap.end_us - tap.start_us, 120'000);
      EXPECT_LE(tap.end_us - tap.start_us, 200'000);
      // The fingertip dips 15–25 mm below the palm-relative rest pose; the palm barely moves.
      double deepest = 0;
      Eigen::Vector3d palm_min = Eigen::Vector3d::Constant(1e9);
      Eigen::Vector3d palm_max = -palm_min;
      for (const auto& truth : run.truths) {
        if (truth.script_time_us < tap.start_us || truth.script_time_us > tap.end_us) continue;
        deepest = std::max(deepest, op.fruits_mm()[static_cast<std::size_t>(tap.fruit_index)].y() +
                                        5 - truth.index_tip_mm.y());
        palm_min = palm_min.cwiseMin(truth.palm_position_mm);
        palm_max = palm_max.cwiseMax(truth.palm_position_mm);
      }
      EXPECT_GE(deepest, 14.0);
      EXPECT_LE(deepest, 25.0);
      EXPECT_LT((palm_max - palm_min).norm(), 1e-9);  // the script holds the palm at the fruit
    }
    const auto gap = taps[i + 1].start_us - taps[i].end_us;
    EXPECT_GE(gap, 100'000);
    EXPECT_LE(gap, 250'000);
    EXPECT_EQ(doubles[i / 2].start_us, taps[i].start_us);
    EXPECT_EQ(doubles[i / 2].end_us, taps[i + 1].end_us);
  }
}

TEST(ScriptedOperatorTest, MeasuredIndexTipDipsRelativeToThePalmDuringEachTap) {
  ScriptedOperator op(Fast(6));
  const ScriptRun run = RunAll(op);
  for (const ScriptedEvent& tap : EventsOf(op, ScriptedEventKind::kTap)) {
    double rest = 0;
    double lowest = 1e9;
    for (std::size_t i = 0; i < run.frames.size(); ++i) {
      if (!run.frames[i].hand) continue;
      const auto& h = *run.frames[i].hand;
      const double relative =
          h.finger(hand::Finger::kIndex).tip_position_mm.y() - h.palm_position_mm.y();
      if (run.truths[i].script_time_us < tap.start_us) rest = relative;
      if (run.truths[i].script_time_us >= tap.start_us &&
          run.truths[i].script_time_us <= tap.end_us) {
        lowest = std::min(lowest, relative);
      }
    }
    EXPECT_GT(rest - lowest, 11.0) << "tap at " << tap.start_us;
  }
}

// Palm minus truth over the still hold before the first tap of a single, long-paused fruit.
std::vector<Eigen::Vector3d> StillResiduals(ScriptedOperatorOptions options) {
  options.fruits_mm = {Eigen::Vector3d(30, 220, -20)};
  options.pause_before_tap_s = {5.0, 5.0};
  options.hand_loss_probability = 0;
  ScriptedOperator op(options);
  const ScriptRun run = RunAll(op);
  const ScriptedEvent reach = EventsOf(op, ScriptedEventKind::kReach).front();
  std::vector<Eigen::Vector3d> residuals;
  for (std::size_t i = 0; i < run.frames.size(); ++i) {
    const auto t = run.truths[i].script_time_us;
    if (t > reach.end_us + 100'000 && t < reach.end_us + 4'900'000) {
      residuals.push_back(run.frames[i].hand->palm_position_mm - run.truths[i].palm_position_mm);
    }
  }
  return residuals;
}

TEST(ScriptedOperatorTest, StillHandFluctuatesAboutAsMuchAsTheSeedsTableThree) {
  const ScriptedOperatorOptions options = Fast(11);
  const auto residuals = StillResiduals(options);
  ASSERT_GT(residuals.size(), 400u);
  for (int axis = 0; axis < 3; ++axis) {
    double lo = 1e9, hi = -1e9, sum = 0, sum_sq = 0;
    for (const auto& r : residuals) {
      lo = std::min(lo, r[axis]);
      hi = std::max(hi, r[axis]);
      sum += r[axis];
      sum_sq += r[axis] * r[axis];
    }
    const double n = static_cast<double>(residuals.size());
    const double sd = std::sqrt(sum_sq / n - (sum / n) * (sum / n));
    EXPECT_NEAR(sd, options.static_range_mm[axis] / 6, 0.15 * options.static_range_mm[axis] / 6)
        << "axis " << axis;
    EXPECT_GT(hi - lo, 0.7 * options.static_range_mm[axis]) << "axis " << axis;
    EXPECT_LT(hi - lo, 1.4 * options.static_range_mm[axis]) << "axis " << axis;
  }
}

TEST(ScriptedOperatorTest, TremorAloneOscillatesAtEightToTwelveHertz) {
  ScriptedOperatorOptions options = Fast(12);
  options.static_range_mm = Eigen::Vector3d::Zero();  // no sensor noise: tremor only
  const auto residuals = StillResiduals(options);
  const double duration_s = static_cast<double>(residuals.size()) / options.frame_rate_hz;
  for (int axis = 0; axis < 3; ++axis) {
    int crossings = 0;
    double peak = 0;
    for (std::size_t i = 1; i < residuals.size(); ++i) {
      crossings += (residuals[i - 1][axis] < 0) != (residuals[i][axis] < 0) ? 1 : 0;
      peak = std::max(peak, std::abs(residuals[i][axis]));
    }
    const double frequency_hz = crossings / 2.0 / duration_s;
    EXPECT_GE(frequency_hz, 7.5) << "axis " << axis;
    EXPECT_LE(frequency_hz, 12.5) << "axis " << axis;
    EXPECT_NEAR(peak, options.tremor_amplitude_mm, 0.02) << "axis " << axis;
  }
}

TEST(ScriptedOperatorTest, HandLossGivesNoHandFramesThenANewHandId) {
  ScriptedOperatorOptions options = Fast(13);
  options.hand_loss_probability = 1;
  ScriptedOperator op(options);
  const ScriptRun run = RunAll(op);
  const auto losses = EventsOf(op, ScriptedEventKind::kHandLoss);
  ASSERT_EQ(losses.size(), op.fruits_mm().size());
  std::set<std::int32_t> ids;
  for (std::size_t i = 0; i < run.frames.size(); ++i) {
    const auto t = run.truths[i].script_time_us;
    const bool inside = std::any_of(losses.begin(), losses.end(), [&](const ScriptedEvent& loss) {
      return t >= loss.start_us && t < loss.end_us;
    });
    EXPECT_EQ(run.frames[i].hand.has_value(), !inside) << "t " << t;
    EXPECT_EQ(run.truths[i].hand_present, !inside);
    if (run.frames[i].hand) ids.insert(run.frames[i].hand->id);
    if (i > 0 && run.frames[i].hand && !run.frames[i - 1].hand) {
      EXPECT_EQ(run.frames[i].hand->visible_time_us, 0);
    }
  }
  EXPECT_EQ(ids.size(), losses.size() + 1);
  // No tap happens while the hand is away or just back.
  for (const ScriptedEvent& tap : EventsOf(op, ScriptedEventKind::kTap)) {
    for (const ScriptedEvent& loss : losses)
      EXPECT_FALSE(tap.start_us < loss.end_us + 300'000 && tap.end_us > loss.start_us);
  }
}

TEST(ScriptedOperatorTest, FramesComeAtTheConfiguredRateAndTheScriptEnds) {
  ScriptedOperator op(Fast(14));
  const ScriptRun run = RunAll(op);
  ASSERT_GT(run.frames.size(), 100u);
  for (std::size_t i = 1; i < run.frames.size(); ++i) {
    EXPECT_NEAR(static_cast<double>(run.frames[i].timestamp_us - run.frames[i - 1].timestamp_us),
                1e6 / 110, 1.0);
    EXPECT_EQ(run.frames[i].frame_id, run.frames[i - 1].frame_id + 1);
  }
  EXPECT_LE(run.frames.back().timestamp_us, op.script_duration_us());
  hand::HandFrame frame;
  EXPECT_EQ(op.Next(&frame, kWait), SourceStatus::kEnd);
  EXPECT_EQ(op.Health().state, SourceState::kEnded);
  EXPECT_EQ(op.Health().frames_delivered, run.frames.size());
}

TEST(ScriptedOperatorTest, LoopKeepsTimeIncreasingAndTheHandContinuous) {
  ScriptedOperatorOptions options = Fast(15);
  options.loop = true;
  options.hand_loss_probability = 0;
  ScriptedOperator op(options);
  hand::HandFrame previous;
  hand::HandFrame frame;
  ASSERT_EQ(op.Next(&previous, kWait), SourceStatus::kFrame);
  const auto frames_per_pass = static_cast<int>(op.script_duration_us() * 110 / 1'000'000);
  for (int i = 0; i < 2 * frames_per_pass + 10; ++i) {
    ASSERT_EQ(op.Next(&frame, kWait), SourceStatus::kFrame);
    EXPECT_GT(frame.timestamp_us, previous.timestamp_us);
    EXPECT_LT((frame.hand->palm_position_mm - previous.hand->palm_position_mm).norm(), 10.0);
    EXPECT_EQ(frame.hand->id, previous.hand->id);
    previous = frame;
  }
  EXPECT_EQ(op.truth().cycle, 2);
}

TEST(ScriptedOperatorTest, RealtimePacingTakesAboutTheScriptedTime) {
  ScriptedOperatorOptions options = Fast(16);
  options.realtime = true;
  ScriptedOperator op(options);
  hand::HandFrame frame;
  const auto start = std::chrono::steady_clock::now();
  int frames = 0;
  while (frames < 55)
    frames += op.Next(&frame, std::chrono::milliseconds(50)) == SourceStatus::kFrame;
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_GE(elapsed_s, 0.95 * static_cast<double>(frame.timestamp_us) * 1e-6);
  EXPECT_LT(elapsed_s, 5.0);
}

TEST(ScriptedOperatorTest, DrawnFruitsLieInsideTheRegion) {
  ScriptedOperatorOptions options = Fast(17);
  options.fruit_count = 50;
  ScriptedOperator op(options);
  ASSERT_EQ(op.fruits_mm().size(), 50u);
  for (const auto& fruit : op.fruits_mm()) {
    EXPECT_TRUE(((fruit - options.region_center_mm).cwiseAbs().array() <=
                 options.region_size_mm.array() / 2)
                    .all());
  }
}

// The timestamp at which the script moves on from its first frame at or after script time
// `t_us` (a held frame repeats that script time), with the arm reported moving while
// `moving(timestamp_us)` holds.
template <typename Moving>
std::int64_t TimestampPast(ScriptedOperator& op, std::int64_t t_us, Moving moving) {
  hand::HandFrame frame;
  std::int64_t first_at = -1;
  while (true) {
    op.SetArmMoving(moving(frame.timestamp_us));
    if (op.Next(&frame, kWait) != SourceStatus::kFrame) return -1;
    const std::int64_t script_us = op.truth().script_time_us;
    if (first_at >= 0 && script_us > first_at) return frame.timestamp_us;
    if (first_at < 0 && script_us >= t_us) first_at = script_us;
  }
}

// The first tap of a double tap waits while the arm still moves; the second follows the first
// as scripted, so the double tap keeps its timing.
TEST(ScriptedOperatorTest, TheFirstTapWaitsForTheArmAndTheSecondKeepsItsGap) {
  ScriptedOperator op(Fast(3));
  const std::vector<ScriptedEvent> taps = EventsOf(op, ScriptedEventKind::kTap);
  ASSERT_GE(taps.size(), 2u);
  const double period_us = 1e6 / Fast(3).frame_rate_hz;
  const std::int64_t arrives_us = taps[0].start_us + 500'000;  // the arm, 0.5 s late
  const auto moving = [&](std::int64_t now_us) { return now_us < arrives_us; };
  const std::int64_t first = TimestampPast(op, taps[0].start_us, moving);
  EXPECT_NEAR(static_cast<double>(first), static_cast<double>(arrives_us), 4 * period_us);
  // The arm moves again (the palm follows the tap): the second tap is not held.
  const std::int64_t second =
      TimestampPast(op, taps[1].start_us, [](std::int64_t) { return true; });
  EXPECT_NEAR(static_cast<double>(second - first),
              static_cast<double>(taps[1].start_us - taps[0].start_us), 2 * period_us);
}

TEST(ScriptedOperatorTest, AnArmThatNeverSettlesDelaysTheTapByAtMostTheLimit) {
  ScriptedOperator op(Fast(3));
  const std::vector<ScriptedEvent> taps = EventsOf(op, ScriptedEventKind::kTap);
  ASSERT_FALSE(taps.empty());
  const std::int64_t first = TimestampPast(op, taps[0].start_us, [](std::int64_t) { return true; });
  EXPECT_NEAR(static_cast<double>(first - taps[0].start_us),
              static_cast<double>(ScriptedOperator::kMaxTapWaitUs), 2e6 / Fast(3).frame_rate_hz);
}

}  // namespace
}  // namespace handpick::sources

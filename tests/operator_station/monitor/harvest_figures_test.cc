#include "shared/harvest_log/harvest_figures.h"

#include <gtest/gtest.h>

#include <cstring>

#include "operator_station/monitor/report/harvest_figures_export.h"

namespace handpick::report {
namespace {

using harvest_log::FaultRow;
using harvest_log::PickRow;
using harvest_log::SessionRow;

constexpr std::int64_t kHour = 3'600'000'000;
constexpr std::int64_t kT0 = 500'000 * kHour;  // on an hour boundary

template <std::size_t N>
void Set(std::array<char, N>& out, const char* text) {
  out.fill('\0');
  std::strncpy(out.data(), text, N - 1);
}

PickRow Pick(std::uint64_t session, double start_s, double end_s,
             const char* outcome = "OUTCOME_COMPLETED", const char* reason = "") {
  PickRow p;
  Set(p.robot_id, "arm1");
  p.session_id = session;
  p.start_us = kT0 + static_cast<std::int64_t>(start_s * 1e6);
  p.end_us = kT0 + static_cast<std::int64_t>(end_s * 1e6);
  Set(p.outcome, outcome);
  Set(p.reason, reason);
  return p;
}

TEST(HarvestFiguresTest, OperatorTimeRunsFromThePreviousPickOfTheSessionAndSkipsBreaks) {
  const std::vector<PickRow> picks = {
      Pick(1, 10, 20),         // first of session 1: targeting unknown
      Pick(1, 26, 38),         // 6 s after the previous
      Pick(1, 38 + 400, 450),  // after a 400 s break: left out
      Pick(2, 460, 470),       // first of session 2
      Pick(2, 474, 480, "OUTCOME_ABORTED", "stopped by the operator"),
      Pick(2, 483, 495),  // 3 s after the aborted one
  };
  const harvest_log::HarvestFigures f = harvest_log::ComputeFigures(picks, {}, {});
  EXPECT_EQ(f.picks, 6u);
  EXPECT_EQ(f.completed, 5u);
  EXPECT_DOUBLE_EQ(f.success_rate, 5.0 / 6);
  ASSERT_EQ(f.operator_s.count, 2u);
  EXPECT_DOUBLE_EQ(f.operator_s.mean, 4.5);
  EXPECT_EQ(f.automatic_s.count, 5u);
  EXPECT_DOUBLE_EQ(f.automatic_s.mean, (10 + 12 + 12 + 10 + 12) / 5.0);
  EXPECT_DOUBLE_EQ(f.automatic_s.median, 12);
  ASSERT_EQ(f.failure_reasons.size(), 1u);
  EXPECT_EQ(f.failure_reasons[0].reason, "stopped by the operator");
  ASSERT_EQ(f.per_hour.size(), 1u);
  EXPECT_EQ(f.per_hour[0].hour_start_us, kT0);
  EXPECT_EQ(f.per_hour[0].completed, 5u);
  EXPECT_EQ(f.per_hour[0].failed, 1u);
}

TEST(HarvestFiguresTest, HoursWithoutPicksAreZeroAndTheHistogramKeepsEveryFruit) {
  std::vector<PickRow> picks = {Pick(1, 0, 10), Pick(1, 15, 25),
                                Pick(1, 3 * 3600 + 5, 3 * 3600 + 600)};
  const harvest_log::HarvestFigures f = harvest_log::ComputeFigures(picks, {}, {});
  ASSERT_EQ(f.per_hour.size(), 4u);
  EXPECT_EQ(f.per_hour[1].completed + f.per_hour[1].failed, 0u);
  EXPECT_EQ(f.per_hour[3].completed, 1u);
  std::uint32_t total = 0;
  for (auto c : f.automatic_histogram.counts) total += c;
  EXPECT_EQ(total, 3u) << "a 595 s outlier lands in the last bin, not lost";
  EXPECT_GT(f.automatic_histogram.bin_s, 0);
}

TEST(HarvestFiguresTest, PositionsServosSessionsAndFaults) {
  PickRow placed = Pick(1, 0, 10);
  placed.target_known = true;
  placed.target_m = {0.3, -0.1, 0.2};
  placed.peak_temperature_c = {40, 41, 42, 43, 44, 45};
  PickRow unplaced = Pick(1, 20, 30, "OUTCOME_TIMEOUT", "the stalk was not cut in time");
  SessionRow session;
  session.tracking_s = 100;
  session.targets_late = 4;
  session.longest_link_gap_ms = 250;
  FaultRow raised;
  Set(raised.code, "FAULT_SERVO_TIMEOUT");
  FaultRow cleared = raised;
  cleared.active = false;
  const harvest_log::HarvestFigures f =
      harvest_log::ComputeFigures({placed, unplaced}, {session, session}, {raised, cleared});
  ASSERT_EQ(f.positions.size(), 1u);
  EXPECT_TRUE(f.positions[0].completed);
  EXPECT_EQ(f.picks_without_target, 1u);
  ASSERT_EQ(f.servos.size(), 6u);
  ASSERT_EQ(f.servos[5].peak_temperature_c.size(), 1u) << "a pick without readings is not drawn";
  EXPECT_DOUBLE_EQ(f.servos[5].peak_temperature_c[0], 45);
  EXPECT_EQ(f.sessions.sessions, 2u);
  EXPECT_DOUBLE_EQ(f.sessions.tracking_s, 200);
  EXPECT_EQ(f.sessions.targets_late, 8u);
  ASSERT_EQ(f.faults.size(), 1u);
  EXPECT_EQ(f.faults[0].raised, 1u) << "a clearing is not a fault raised";

  const std::string csv = FiguresToCsv(f);
  EXPECT_NE(csv.find("\nfailure_reasons,OUTCOME_TIMEOUT,the stalk was not cut in time,1\n"),
            std::string::npos)
      << csv;
  EXPECT_EQ(FiguresToJson(f)["positions"][0]["target_m"][1], -0.1);
}

TEST(HarvestFiguresTest, AnEmptyLogGivesZerosNotACrash) {
  const harvest_log::HarvestFigures f = harvest_log::ComputeFigures({}, {}, {});
  EXPECT_EQ(f.picks, 0u);
  EXPECT_TRUE(f.per_hour.empty());
  EXPECT_EQ(f.automatic_s.count, 0u);
  EXPECT_DOUBLE_EQ(f.success_rate, 0);
}

}  // namespace
}  // namespace handpick::report

// The monitor's readers never push back on publishers and keep late-joiner history only where
// asked.
#include "operator_station/monitor/monitor_qos.h"

#include <gtest/gtest.h>

namespace handpick::monitor {
namespace {

dds_reliability_kind_t Reliability(const dds::Qos& qos) {
  dds_reliability_kind_t kind{};
  dds_duration_t blocking = 0;
  EXPECT_TRUE(dds_qget_reliability(qos.get(), &kind, &blocking));
  return kind;
}

dds_durability_kind_t Durability(const dds::Qos& qos) {
  dds_durability_kind_t kind{};
  EXPECT_TRUE(dds_qget_durability(qos.get(), &kind));
  return kind;
}

std::int32_t KeepLastDepth(const dds::Qos& qos) {
  dds_history_kind_t kind{};
  std::int32_t depth = 0;
  EXPECT_TRUE(dds_qget_history(qos.get(), &kind, &depth));
  EXPECT_EQ(kind, DDS_HISTORY_KEEP_LAST);
  return depth;
}

TEST(MonitorQos, CommandReaderIsBestEffortSoItNeverBlocksTheStation) {
  const dds::Qos qos = MonitorReaderQos(dds::Role::kCommand);
  EXPECT_EQ(Reliability(qos), DDS_RELIABILITY_BEST_EFFORT);
  EXPECT_EQ(KeepLastDepth(qos), kMonitorStreamDepth);
  EXPECT_EQ(Durability(qos), DDS_DURABILITY_VOLATILE);
}

TEST(MonitorQos, StreamsKeepADeepHistoryBetweenTakes) {
  for (dds::Role role : {dds::Role::kTarget, dds::Role::kTelemetry}) {
    const dds::Qos qos = MonitorReaderQos(role);
    EXPECT_EQ(Reliability(qos), DDS_RELIABILITY_BEST_EFFORT) << dds::RoleName(role);
    EXPECT_EQ(KeepLastDepth(qos), kMonitorStreamDepth) << dds::RoleName(role);
  }
}

TEST(MonitorQos, StatusAndEventsKeepTheLateJoinerHistoryUnlessAskedNot) {
  for (dds::Role role : {dds::Role::kStatus, dds::Role::kEvent}) {
    EXPECT_EQ(Reliability(MonitorReaderQos(role)), DDS_RELIABILITY_RELIABLE);
    EXPECT_EQ(Durability(MonitorReaderQos(role)), DDS_DURABILITY_TRANSIENT_LOCAL);
    EXPECT_EQ(Durability(MonitorReaderQos(role, false)), DDS_DURABILITY_VOLATILE);
  }
}

}  // namespace
}  // namespace handpick::monitor

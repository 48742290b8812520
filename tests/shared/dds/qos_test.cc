#include "shared/dds/qos.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "shared/dds/topic_traits.h"

namespace handpick::dds {
namespace {

using std::chrono::milliseconds;

struct ReadBack {
  dds_reliability_kind_t reliability{};
  dds_duration_t max_blocking = 0;
  dds_history_kind_t history{};
  int32_t depth = 0;
  dds_durability_kind_t durability{};
  bool has_deadline = false;
  dds_duration_t deadline = 0;
  bool has_liveliness = false;
  dds_liveliness_kind_t liveliness{};
  dds_duration_t lease = 0;
};

ReadBack Read(const Qos& qos) {
  ReadBack r;
  EXPECT_TRUE(dds_qget_reliability(qos.get(), &r.reliability, &r.max_blocking));
  EXPECT_TRUE(dds_qget_history(qos.get(), &r.history, &r.depth));
  EXPECT_TRUE(dds_qget_durability(qos.get(), &r.durability));
  r.has_deadline = dds_qget_deadline(qos.get(), &r.deadline);
  r.has_liveliness = dds_qget_liveliness(qos.get(), &r.liveliness, &r.lease);
  return r;
}

TEST(QosTest, TargetIsLatestWinsBestEffortWithDeadlineAndShortLease) {
  RoleTiming timing;
  timing.target_deadline = milliseconds(80);
  timing.target_lease = milliseconds(250);
  const ReadBack r = Read(QosFor(Role::kTarget, timing));
  EXPECT_EQ(r.reliability, DDS_RELIABILITY_BEST_EFFORT);
  EXPECT_EQ(r.history, DDS_HISTORY_KEEP_LAST);
  EXPECT_EQ(r.depth, 1);
  EXPECT_EQ(r.durability, DDS_DURABILITY_VOLATILE);
  ASSERT_TRUE(r.has_deadline);
  EXPECT_EQ(r.deadline, DDS_MSECS(80));
  ASSERT_TRUE(r.has_liveliness);
  EXPECT_EQ(r.liveliness, DDS_LIVELINESS_AUTOMATIC);
  EXPECT_EQ(r.lease, DDS_MSECS(250));
}

TEST(QosTest, CommandIsReliableKeepAllWithABoundedQueue) {
  RoleTiming timing;
  timing.command_queue_depth = 64;
  timing.reliable_max_blocking = milliseconds(15);
  const Qos qos = QosFor(Role::kCommand, timing);
  const ReadBack r = Read(qos);
  EXPECT_EQ(r.reliability, DDS_RELIABILITY_RELIABLE);
  EXPECT_EQ(r.max_blocking, DDS_MSECS(15));
  EXPECT_EQ(r.history, DDS_HISTORY_KEEP_ALL);
  EXPECT_EQ(r.durability, DDS_DURABILITY_VOLATILE);  // never replay old commands
  EXPECT_FALSE(r.has_deadline);
  int32_t max_samples = 0, max_instances = 0, per_instance = 0;
  ASSERT_TRUE(dds_qget_resource_limits(qos.get(), &max_samples, &max_instances, &per_instance));
  EXPECT_EQ(max_samples, 64);
  EXPECT_EQ(per_instance, 64);
}

TEST(QosTest, StatusIsReliableTransientLocalLatestPerRobot) {
  const ReadBack r = Read(QosFor(Role::kStatus));
  EXPECT_EQ(r.reliability, DDS_RELIABILITY_RELIABLE);
  EXPECT_EQ(r.durability, DDS_DURABILITY_TRANSIENT_LOCAL);
  EXPECT_EQ(r.history, DDS_HISTORY_KEEP_LAST);
  EXPECT_EQ(r.depth, 1);
}

TEST(QosTest, EventsKeepARecentHistoryForLateJoiners) {
  RoleTiming timing;
  timing.event_history_depth = 12;
  const Qos qos = QosFor(Role::kEvent, timing);
  const ReadBack r = Read(qos);
  EXPECT_EQ(r.reliability, DDS_RELIABILITY_RELIABLE);
  EXPECT_EQ(r.durability, DDS_DURABILITY_TRANSIENT_LOCAL);
  EXPECT_EQ(r.depth, 12);
  // Late joiners are served from the durability service's history, so it must be as deep.
  dds_duration_t cleanup_delay = 0;
  dds_history_kind_t kind = DDS_HISTORY_KEEP_ALL;
  int32_t depth = 0, max_samples = 0, max_instances = 0, max_per_instance = 0;
  ASSERT_TRUE(dds_qget_durability_service(qos.get(), &cleanup_delay, &kind, &depth, &max_samples,
                                          &max_instances, &max_per_instance));
  EXPECT_EQ(kind, DDS_HISTORY_KEEP_LAST);
  EXPECT_EQ(depth, 12);
}

TEST(QosTest, TelemetryIsBestEffortLatestWithLiveliness) {
  RoleTiming timing;
  timing.telemetry_lease = milliseconds(1500);
  const ReadBack r = Read(QosFor(Role::kTelemetry, timing));
  EXPECT_EQ(r.reliability, DDS_RELIABILITY_BEST_EFFORT);
  EXPECT_EQ(r.depth, 1);
  EXPECT_FALSE(r.has_deadline);
  EXPECT_EQ(r.lease, DDS_MSECS(1500));
}

int32_t HistoryDepth(const Qos& qos) {
  dds_history_kind_t kind{};
  int32_t depth = -2;
  EXPECT_TRUE(dds_qget_history(qos.get(), &kind, &depth));
  return depth;
}

TEST(QosTest, CopiesAreIndependent) {
  Qos a;
  a.KeepLast(3);
  Qos b = a;
  b.KeepLast(7);
  EXPECT_EQ(HistoryDepth(a), 3);
  EXPECT_EQ(HistoryDepth(b), 7);
  Qos c = std::move(b);
  EXPECT_EQ(HistoryDepth(c), 7);
  a = c;
  EXPECT_EQ(HistoryDepth(a), 7);
}

TEST(QosTest, EveryTopicHasTheRoleTheDesignGivesIt) {
  EXPECT_EQ(TopicTraits<handpick_TargetPose>::kRole, Role::kTarget);
  EXPECT_EQ(TopicTraits<handpick_OperatorCommand>::kRole, Role::kCommand);
  EXPECT_EQ(TopicTraits<handpick_GestureEvent>::kRole, Role::kCommand);
  EXPECT_EQ(TopicTraits<handpick_RobotStatus>::kRole, Role::kStatus);
  EXPECT_EQ(TopicTraits<handpick_HarvestEvent>::kRole, Role::kEvent);
  EXPECT_EQ(TopicTraits<handpick_Fault>::kRole, Role::kEvent);
  EXPECT_EQ(TopicTraits<handpick_JointState>::kRole, Role::kTelemetry);
  EXPECT_EQ(TopicTraits<handpick_HandFrameSample>::kRole, Role::kTelemetry);
  EXPECT_STREQ(RoleName(Role::kCommand), "command");
}

// The partitions a QoS names; empty for the default partition.
std::vector<std::string> Partitions(const Qos& qos) {
  uint32_t n = 0;
  char** names = nullptr;
  std::vector<std::string> out;
  if (!dds_qget_partition(qos.get(), &n, &names)) return out;
  for (uint32_t i = 0; i < n; ++i) {
    out.emplace_back(names[i]);
    dds_free(names[i]);
  }
  dds_free(names);
  return out;
}

TEST(QosTest, WatchersReadTargetsAndTelemetryFromTheirOwnPartitionOnly) {
  const std::vector<std::string> watchers{kWatcherPartition};
  EXPECT_EQ(Partitions(WatcherQos(Role::kTarget)), watchers);
  for (Role role : {Role::kTarget, Role::kTelemetry}) {
    EXPECT_TRUE(Partitions(QosFor(role)).empty()) << RoleName(role) << ": the peer's copy";
    EXPECT_EQ(Partitions(QosForWatcher(role)), watchers) << RoleName(role);
  }
  for (Role role : {Role::kCommand, Role::kStatus, Role::kEvent}) {
    EXPECT_TRUE(Partitions(QosForWatcher(role)).empty()) << RoleName(role) << ": the original";
  }
}

}  // namespace
}  // namespace handpick::dds

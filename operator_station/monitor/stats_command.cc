#include "operator_station/monitor/stats_command.h"

#include <algorithm>
#include <chrono>
#include <thread>

#include "operator_station/monitor/believed_samples.h"
#include "operator_station/monitor/monitor_qos.h"
#include "operator_station/monitor/stats_collector.h"
#include "operator_station/monitor/stop_signal.h"
#include "shared/app/program.h"
#include "shared/dds/reader.h"
#include "shared/dds/wait_set.h"
#include "shared/logging/logging.h"
#include "shared/wire/sample_json.h"

namespace handpick::monitor {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

constexpr auto kStatsWaitSlice = 100ms;
// After each take the feed rests this long, so a stream wakes the monitor 50 times a second
// instead of once per sample (a 120 Hz target stream and a 100 Hz joint state woke each of 20
// monitors 220 times a second). The readers' history (kMonitorStreamDepth) holds 256 samples
// of each stream, five times what 1 kHz targets bring in a rest; the report uses the samples'
// own timestamps, so when they are taken changes nothing in it.
constexpr auto kStatsBatchRest = 20ms;
// Values kept per latency/duration series: an hour of 1 kHz targets.
constexpr std::size_t kSeriesCapacityMax = 3'600'000;

template <class T>
dds::ReaderOptions WindowReaderOptions(const std::string& robot_id) {
  return {.robot_id = robot_id,
          .max_samples_per_take = 256,
          .qos = MonitorReaderQos(dds::TopicTraits<T>::kRole, /*with_history=*/false)};
}

// The four readers of a stats window, all woken through one WaitSet.
class StatsFeed {
 public:
  StatsFeed(const dds::Participant& participant, const std::string& robot_id)
      : believed_(robot_id),
        targets_(participant, WindowReaderOptions<handpick_TargetPose>(robot_id)),
        joint_states_(participant, WindowReaderOptions<handpick_JointState>(robot_id)),
        harvests_(participant, WindowReaderOptions<handpick_HarvestEvent>(robot_id)),
        faults_(participant, WindowReaderOptions<handpick_Fault>(robot_id)),
        waitset_(participant) {
    waitset_.AttachData(targets_.handle(), 1);
    waitset_.AttachData(joint_states_.handle(), 2);
    waitset_.AttachData(harvests_.handle(), 3);
    waitset_.AttachData(faults_.handle(), 4);
  }

  // Waits up to `timeout`, then adds everything taken to `collector`; false on a DDS failure.
  bool Poll(std::chrono::nanoseconds timeout, StatsCollector& collector) {
    const auto woke = waitset_.Wait(timeout);
    if (!woke.ok()) return Fail(woke.status());
    const bool ok = Drain(targets_, collector) && Drain(joint_states_, collector) &&
                    Drain(harvests_, collector) && Drain(faults_, collector);
    believed_.Report();
    return ok;
  }

 private:
  template <class T>
  bool Drain(dds::Reader<T>& reader, StatsCollector& collector) {
    const dds::Status status =
        believed_.TakeBelieved(reader, [&](const T& sample) { collector.Add(sample); });
    return status.ok() || Fail(status);
  }
  static bool Fail(const dds::Status& status) {
    logging::Get("monitor")->error("{}", status.ToString());
    return false;
  }

  BelievedSamples believed_;
  dds::Reader<handpick_TargetPose> targets_;
  dds::Reader<handpick_JointState> joint_states_;
  dds::Reader<handpick_HarvestEvent> harvests_;
  dds::Reader<handpick_Fault> faults_;
  dds::WaitSet waitset_;
};

}  // namespace

int RunStats(const dds::Participant& participant, const StatsOptions& options, std::ostream& out) {
  const auto capacity = static_cast<std::size_t>(
      std::clamp(options.seconds * 1000.0, 1000.0, static_cast<double>(kSeriesCapacityMax)));
  StatsCollector collector(capacity);
  StatsFeed feed(participant, options.robot_id);
  const auto start = Clock::now();
  const auto end = start + std::chrono::duration_cast<Clock::duration>(
                               std::chrono::duration<double>(options.seconds));
  while (!StopRequested()) {
    const auto now = Clock::now();
    if (now >= end) break;
    if (!feed.Poll(std::min<Clock::duration>(kStatsWaitSlice, end - now), collector)) {
      return app::kExitFailure;
    }
    std::this_thread::sleep_until(std::min(Clock::now() + kStatsBatchRest, end));
  }
  const double elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
  const StatsReport report = collector.Report(std::min(elapsed_s, options.seconds));
  out << (options.json ? wire::ToJsonLine(ToJson(report)) + "\n" : FormatStatsText(report))
      << std::flush;
  if (!report.robots.empty()) return app::kExitOk;
  logging::Get("monitor")->error(
      "nothing received on domain {} in {:.1f} s; are robot_server and operator_station running "
      "with the same --domain?",
      participant.domain_id(), elapsed_s);
  return app::kExitFailure;
}

}  // namespace handpick::monitor

#include "operator_station/monitor/echo_command.h"

#include <fmt/format.h>

#include <chrono>

#include "operator_station/monitor/human_text.h"
#include "operator_station/monitor/monitor_qos.h"
#include "operator_station/monitor/stop_signal.h"
#include "shared/app/program.h"
#include "shared/dds/reader.h"
#include "shared/dds/wait_set.h"
#include "shared/dds/wire_version.h"
#include "shared/logging/logging.h"
#include "shared/wire/sample_json.h"
#include "shared/wire/topic_dispatch.h"

namespace handpick::monitor {
namespace {

using namespace std::chrono_literals;

constexpr dds::WaitToken kData = 1;
constexpr auto kStopPollPeriod = 100ms;

// One JSON line, or a readable block titled "joint_state arm1".
template <class T>
std::string Render(const T& sample, const EchoOptions& options) {
  const nlohmann::json fields = wire::ToJson(sample);
  if (options.json) return wire::ToJsonLine(fields) + "\n";
  return FormatHuman(
      fmt::format("{} {}", wire::ShortTopicName(options.topic), dds::TextOf(sample.robot_id)),
      fields);
}

// Samples of another contract version are still printed (that is what a monitor is for),
// with one warning per sender.
template <class T>
void WarnOnWireMismatch(const T& sample, logging::LogThrottle& throttle) {
  if (dds::CheckWireVersion(sample) == dds::WireCheck::kMatch) return;
  if (throttle.Allow(std::chrono::steady_clock::now())) {
    logging::Get("monitor")->warn("{}", dds::DescribeWireMismatch(sample));
  }
}

template <class T>
int EchoSamples(const dds::Participant& participant, const EchoOptions& options,
                std::ostream& out) {
  dds::Reader<T> reader(participant, {.robot_id = options.robot_id,
                                      .max_samples_per_take = 64,
                                      .qos = MonitorReaderQos(dds::TopicTraits<T>::kRole)});
  dds::WaitSet waitset(participant);
  waitset.AttachData(reader.handle(), kData);
  logging::LogThrottle mismatch_throttle(std::chrono::seconds(10));
  std::uint64_t printed = 0;
  while (!StopRequested()) {
    if (const auto woke = waitset.Wait(kStopPollPeriod); !woke.ok()) {
      logging::Get("monitor")->error("{}", woke.status().ToString());
      return app::kExitFailure;
    }
    const auto taken = reader.Take();
    if (!taken.ok()) {
      logging::Get("monitor")->error("{}", taken.status().ToString());
      return app::kExitFailure;
    }
    for (const T& sample : taken->samples) {
      WarnOnWireMismatch(sample, mismatch_throttle);
      out << Render(sample, options) << std::flush;
      if (options.count > 0 && ++printed >= options.count) return app::kExitOk;
    }
  }
  return app::kExitOk;
}

}  // namespace

int RunEcho(const dds::Participant& participant, const EchoOptions& options, std::ostream& out) {
  return wire::VisitTopicType(options.topic, [&]<class T>(std::type_identity<T>) {
    return EchoSamples<T>(participant, options, out);
  });
}

}  // namespace handpick::monitor

#include "operator_station/monitor/recording/replay_command.h"

#include <chrono>
#include <thread>
#include <vector>

#include "operator_station/monitor/recording/telemetry_publisher.h"
#include "shared/app/program.h"
#include "shared/logging/logging.h"
#include "shared/mcap/mcap_reader.h"
#include "shared/telemetry/telemetry_channels.h"

namespace handpick::recording {
namespace {

using Clock = std::chrono::steady_clock;
constexpr std::chrono::milliseconds kStopCheckPeriod{100};

struct ReplayCounts {
  std::uint64_t published = 0;
  std::uint64_t skipped = 0;  // derived channels (tf, log), commands without --with-commands
  std::uint64_t failed = 0;
};

std::vector<wire::TopicId> ReplayedTopics(bool with_commands) {
  using wire::TopicId;
  std::vector<TopicId> topics = {
      TopicId::kHandFrame, TopicId::kJointState,   TopicId::kRobotStatus, TopicId::kHarvestEvent,
      TopicId::kFault,     TopicId::kCameraStatus, TopicId::kCameraFrame};
  if (with_commands) {
    topics.insert(topics.end(),
                  {TopicId::kTargetPose, TopicId::kGestureEvent, TopicId::kOperatorCommand});
  }
  return topics;
}

// Sleeps until `deadline` in short steps; false when a stop was requested meanwhile.
bool WaitUntil(Clock::time_point deadline, const std::function<bool()>& stop_requested) {
  while (Clock::now() < deadline) {
    if (stop_requested()) return false;
    std::this_thread::sleep_for(
        std::min<Clock::duration>(deadline - Clock::now(), kStopCheckPeriod));
  }
  return !stop_requested();
}

// One pass over the file at the recorded pace; false when stopped early.
bool ReplayOnce(mcap::McapReader& reader, const ReplayOptions& options,
                TelemetryPublisher& publisher, ReplayCounts& counts,
                const std::function<bool()>& stop_requested) {
  std::optional<std::uint64_t> first_log_time;
  const Clock::time_point start = Clock::now();
  while (auto message = reader.Next()) {
    if (!first_log_time) first_log_time = message->log_time_ns;
    const auto parsed =
        message->channel ? telemetry::ParseChannelName(message->channel->topic) : std::nullopt;
    // The video channel is the recording of the camera_frame topic (telemetry_tap.h).
    const auto topic = parsed && parsed->spec == &telemetry::VideoSpec()
                           ? std::optional(wire::TopicId::kCameraFrame)
                       : parsed ? parsed->spec->topic
                                : std::nullopt;
    if (!topic || !publisher.Publishes(*topic)) {
      ++counts.skipped;
      continue;
    }
    const double offset_s = static_cast<double>(message->log_time_ns - *first_log_time) * 1e-9;
    const auto due = start + std::chrono::duration_cast<Clock::duration>(
                                 std::chrono::duration<double>(offset_s / options.rate));
    if (!WaitUntil(due, stop_requested)) return false;
    if (publisher.Publish(*topic, message->data) == PublishResult::kPublished) {
      ++counts.published;
    } else {
      ++counts.failed;
    }
  }
  return true;
}

}  // namespace

int RunReplay(const dds::Participant& participant, const ReplayOptions& options,
              const std::function<bool()>& stop_requested) {
  const auto log = logging::Get("replay");
  const std::vector<wire::TopicId> topics = ReplayedTopics(options.with_commands);
  TelemetryPublisher publisher(participant, topics);
  if (options.with_commands) {
    log->warn(
        "--with-commands: replaying targets, gestures and commands drives any robot on "
        "this domain");
  }
  ReplayCounts counts;
  bool keep_going = true;
  do {
    mcap::McapReader reader = mcap::McapReader::FromFile(options.path);
    keep_going = ReplayOnce(reader, options, publisher, counts, stop_requested);
    if (reader.end() == mcap::ReadEnd::kCorrupt) {
      log->error("{} is corrupt: {}", options.path, reader.detail());
      return app::kExitFailure;
    }
    if (reader.end() == mcap::ReadEnd::kTruncated) {
      log->warn("{} was cut short ({}); replayed every complete message", options.path,
                reader.detail());
    }
  } while (options.loop && keep_going);
  log->info("replayed {} messages ({} skipped, {} failed) from {}", counts.published,
            counts.skipped, counts.failed, options.path);
  if (counts.failed > 0) log->warn("last DDS failure: {}", publisher.last_error().ToString());
  return counts.failed == 0 ? app::kExitOk : app::kExitFailure;
}

}  // namespace handpick::recording

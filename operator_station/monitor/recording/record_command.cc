#include "operator_station/monitor/recording/record_command.h"

#include <fmt/format.h>

#include <cstring>
#include <iostream>

#include "operator_station/monitor/recording/mcap_recorder.h"
#include "shared/app/program.h"
#include "shared/logging/logging.h"
#include "shared/telemetry/telemetry_tap.h"

namespace handpick::recording {
namespace {

using Clock = std::chrono::steady_clock;
constexpr std::chrono::milliseconds kPollPeriod{100};

void PrintProgress(const RecordOptions& options, const McapRecorder& recorder,
                   Clock::duration elapsed) {
  const double seconds = std::chrono::duration<double>(elapsed).count();
  const auto& stats = recorder.stats();
  std::cerr << fmt::format(
                   "record {}: {:.0f} s, {} messages on {} channels, {:.2f} MiB, {:.0f} msg/s\n",
                   options.path, seconds, stats.messages, recorder.channel_count(),
                   static_cast<double>(stats.file_bytes) / (1024.0 * 1024.0),
                   seconds > 0 ? static_cast<double>(stats.messages) / seconds : 0.0)
            << std::flush;
}

// Polls the tap until stopped, the duration is over or a write fails (`write_status`).
void RecordLoop(const RecordOptions& options, telemetry::TelemetryTap& tap, McapRecorder& recorder,
                mcap::WriteStatus& write_status, const std::function<bool()>& stop_requested) {
  const Clock::time_point start = Clock::now();
  Clock::time_point last_flush = start;
  Clock::time_point last_progress = start;
  const auto duration = std::chrono::duration<double>(options.duration_s);
  while (!stop_requested() && write_status == mcap::WriteStatus::kOk) {
    const Clock::time_point now = Clock::now();
    if (options.duration_s > 0 && now - start >= duration) break;
    if (const dds::Status status = tap.Poll(kPollPeriod); !status.ok()) {
      logging::Get("record")->error("{}", status.ToString());
      break;
    }
    if (now - last_flush >= options.chunk_flush_period) {
      write_status = recorder.Flush();
      last_flush = now;
    }
    if (now - last_progress >= options.progress_period) {
      PrintProgress(options, recorder, now - start);
      last_progress = now;
    }
  }
  PrintProgress(options, recorder, Clock::now() - start);
}

}  // namespace

int RunRecord(const dds::Participant& participant, const RecordOptions& options,
              const kinematics::ArmModel& arm, const std::function<bool()>& stop_requested) {
  McapRecorder recorder(options.path, options.writer);
  mcap::WriteStatus write_status = mcap::WriteStatus::kOk;
  telemetry::TelemetryTap tap(
      participant, {.robot_id = options.robot_id, .reader_qos = options.reader_qos, .arm = arm},
      [&](const telemetry::TapMessage& message) {
        if (write_status == mcap::WriteStatus::kOk) write_status = recorder.Record(message);
      });
  logging::Get("record")->info("recording every handpick topic{} to {} ({} compression)",
                               options.robot_id.empty() ? "" : " of " + options.robot_id,
                               options.path, mcap::CompressionName(options.writer.compression));
  RecordLoop(options, tap, recorder, write_status, stop_requested);
  const mcap::WriteStatus closed = recorder.Close();
  if (write_status == mcap::WriteStatus::kOk) write_status = closed;
  if (write_status != mcap::WriteStatus::kOk) {
    logging::Get("record")->error("writing {} failed: {} ({}); check free space and permissions",
                                  options.path, mcap::WriteStatusName(write_status),
                                  std::strerror(recorder.errno_value()));
    return app::kExitFailure;
  }
  logging::Get("record")->info("wrote {} messages to {}", recorder.stats().messages, options.path);
  return app::kExitOk;
}

}  // namespace handpick::recording

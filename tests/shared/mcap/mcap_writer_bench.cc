// Recording cost: writes a synthetic arm session (joint state + link transforms at 100 Hz,
// targets at 120 Hz, hand frames at 30 Hz, as the tap produces them) with each compression,
// and reports throughput and file size against the uncompressed baseline of the same run.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <vector>

#include "shared/config/config_loader.h"
#include "shared/dds/text_field.h"
#include "shared/mcap/mcap_writer.h"
#include "shared/telemetry/link_transforms.h"
#include "shared/wire/proto_mirror.h"

namespace handpick::mcap {
namespace {

struct Message {
  std::uint16_t channel;
  std::uint64_t time_ns;
  std::string bytes;
};

// `seconds` of messages on channels 0 (joint_state), 1 (tf), 2 (target_pose), 3 (hand_frame).
std::vector<Message> SyntheticSession(double seconds) {
  const auto arm = kinematics::ArmModel::FromConfig(config::LoadRobotConfig(std::nullopt).arm());
  std::vector<Message> messages;
  const std::uint64_t start_ns = 1'700'000'000'000'000'000;
  for (int tick = 0; tick < static_cast<int>(seconds * 1200); ++tick) {  // 1200 Hz base clock
    const double t = tick / 1200.0;
    const auto time_ns = start_ns + static_cast<std::uint64_t>(t * 1e9);
    if (tick % 12 == 0) {
      handpick_JointState state{};
      dds::SetText(state.robot_id, "arm1");
      state.time_us = static_cast<std::int64_t>(time_ns / 1000);
      for (int j = 0; j < 4; ++j) state.joints[j].position_rad = 0.5 * std::sin(t + j);
      messages.push_back({0, time_ns, wire::ToProto(state).SerializeAsString()});
      messages.push_back({1, time_ns,
                          telemetry::LinkTransforms(arm, telemetry::JointAnglesOf(state),
                                                    static_cast<std::int64_t>(time_ns), "arm1/")
                              .SerializeAsString()});
    }
    if (tick % 10 == 0) {
      handpick_TargetPose pose{};
      dds::SetText(pose.robot_id, "arm1");
      pose.seq = static_cast<std::uint64_t>(tick);
      pose.position_m = {0.2 + 0.05 * std::sin(t), 0.1 * std::cos(t), 0.15};
      messages.push_back({2, time_ns, wire::ToProto(pose).SerializeAsString()});
    }
    if (tick % 40 == 0) {
      handpick_HandFrameSample frame{};
      dds::SetText(frame.robot_id, "arm1");
      frame.frame_id = tick;
      frame.hand_present = true;
      frame.palm_position_mm = {30 * std::sin(t), 200 + 20 * std::cos(t), 10 * std::sin(2 * t)};
      messages.push_back({3, time_ns, wire::ToProto(frame).SerializeAsString()});
    }
  }
  return messages;
}

struct Result {
  double seconds;
  std::uint64_t file_bytes;
};

Result WriteOnce(const std::vector<Message>& messages, Compression compression,
                 const std::filesystem::path& path) {
  const auto start = std::chrono::steady_clock::now();
  McapWriter writer(path, {.compression = compression});
  const std::uint16_t schema = writer.AddSchema("bench", "protobuf", "");
  for (const char* topic :
       {"/arm1/joint_state", "/arm1/tf", "/arm1/target_pose", "/arm1/hand_frame"}) {
    writer.AddChannel(schema, topic, "protobuf");
  }
  std::uint32_t sequence = 0;
  for (const Message& m : messages) {
    if (writer.WriteMessage(m.channel, sequence++, m.time_ns, m.time_ns, m.bytes) !=
        WriteStatus::kOk) {
      throw McapError("bench: write failed");
    }
  }
  if (writer.Close() != WriteStatus::kOk) throw McapError("bench: close failed");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return {seconds, writer.stats().file_bytes};
}

}  // namespace
}  // namespace handpick::mcap

int main(int argc, char** argv) {
  using namespace handpick::mcap;
  CLI::App app{"MCAP writer throughput and compression on a synthetic arm session"};
  double session_s = 120;
  app.add_option("--session-seconds", session_s, "Length of the synthetic session")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  const auto messages = SyntheticSession(session_s);
  const auto path = std::filesystem::temp_directory_path() / "handpick_mcap_bench.mcap";
  WriteOnce(messages, Compression::kNone, path);  // warm-up: page cache, allocator
  const Result none = WriteOnce(messages, Compression::kNone, path);
  fmt::print("{} messages ({:.0f} s session), uncompressed file {:.2f} MiB\n", messages.size(),
             session_s, static_cast<double>(none.file_bytes) / (1 << 20));
  fmt::print("{:<6} {:>12} {:>10} {:>14} {:>12}\n", "codec", "msg/s", "MiB/s in", "size vs none",
             "time vs none");
  for (const auto compression : {Compression::kNone, Compression::kZstd, Compression::kLz4}) {
    const Result r =
        compression == Compression::kNone ? none : WriteOnce(messages, compression, path);
    const double message_rate = static_cast<double>(messages.size()) / r.seconds;
    fmt::print("{:<6} {:>12.0f} {:>10.1f} {:>13.3f}x {:>11.2f}x\n",
               compression == Compression::kNone ? "none" : CompressionName(compression),
               message_rate, static_cast<double>(none.file_bytes) / (1 << 20) / r.seconds,
               static_cast<double>(r.file_bytes) / static_cast<double>(none.file_bytes),
               r.seconds / none.seconds);
  }
  std::filesystem::remove(path);
  return 0;
}

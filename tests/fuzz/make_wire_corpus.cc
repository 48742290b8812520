// Writes the seed corpora of the binary fuzz targets: Dynamixel status streams and frames of
// both protocols, and handpick DDS samples serialised by Cyclone (a session that drives the
// robot to tracking and sends targets, and one telemetry sample of every type).
//   fuzz_make_wire_corpus tests/fuzz/corpus
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "handpick_operator.h"
#include "handpick_robot.h"
#include "robot_server/hardware/dynamixel/packet_codec.h"
#include "shared/dds/text_field.h"
#include "shared/dds/wire_version.h"
#include "tests/fuzz/cdr_sample.h"

namespace {

namespace fs = std::filesystem;
namespace dxl = handpick::hardware::dynamixel;
using Bytes = std::vector<std::uint8_t>;

void WriteSeed(const fs::path& dir, const std::string& name, const Bytes& bytes) {
  fs::create_directories(dir);
  std::ofstream(dir / name, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
}

Bytes Frame(dxl::Protocol protocol, std::uint8_t id, std::uint8_t error, const Bytes& params) {
  dxl::Packet packet;
  packet.protocol = protocol;
  packet.id = id;
  packet.error = error;
  packet.Append(params);
  Bytes frame(dxl::kMaxFrameBytes);
  frame.resize(dxl::EncodeFrame(packet, dxl::PacketKind::kStatus, frame));
  return frame;
}

void Append(Bytes* out, const Bytes& more) { out->insert(out->end(), more.begin(), more.end()); }

// `bytes` behind the selector byte that fuzz targets read first.
Bytes Prefixed(std::uint8_t selector, const Bytes& bytes) {
  Bytes out{selector};
  Append(&out, bytes);
  return out;
}

void WriteDynamixelSeeds(const fs::path& root) {
  // Replies a real chain gives: a present-position read (MX-28, 2 bytes), a 2.0 ping reply
  // (model 1060, firmware 38) whose parameters need stuffing, an overload error bit.
  const Bytes v1_read = Frame(dxl::Protocol::kV1, 1, 0x00, {0x00, 0x08});
  const Bytes v1_overload = Frame(dxl::Protocol::kV1, 3, 0x20, {});
  const Bytes v2_ping = Frame(dxl::Protocol::kV2, 1, 0x00, {0x24, 0x04, 0x26});
  const Bytes v2_stuffed = Frame(dxl::Protocol::kV2, 2, 0x00, {0xFF, 0xFF, 0xFD, 0x10});
  Bytes mixed = {0x00, 0xFF};  // line noise, then replies of both protocols
  Append(&mixed, v1_read);
  Append(&mixed, v2_ping);
  Append(&mixed, v1_overload);
  Append(&mixed, v2_stuffed);
  WriteSeed(root / "dynamixel_status", "mixed_chain_both_protocols", Prefixed(0x00, mixed));
  WriteSeed(root / "dynamixel_status", "v1_read_reply", Prefixed(0x01, v1_read));
  WriteSeed(root / "dynamixel_status", "v2_stuffed_reply", Prefixed(0x02, v2_stuffed));
  // Codec: kind, protocol, id, instruction, error, parameter count (LE16), parameters, split.
  WriteSeed(
      root / "dynamixel_codec", "v2_write_goal_stuffed",
      {0x00, 0x01, 0x01, 0x03, 0x00, 0x06, 0x00, 0x74, 0x00, 0xFF, 0xFF, 0xFD, 0x00, 0x05, 0x00});
  WriteSeed(root / "dynamixel_codec", "v1_status_after_garbage",
            {0x01, 0x00, 0x02, 0x00, 0x20, 0x02, 0x00, 0x00, 0x02, 0x03, 0x00, 0xFF, 0x12});
}

// A robot-intake input: records of fuzz_robot_intake.cc (kind, then encoding, length, CDR).
class IntakeSession {
 public:
  template <typename Sample>
  void Send(std::uint8_t record, const Sample& sample, const dds_topic_descriptor_t& type) {
    const Bytes cdr = handpick::fuzz::EncodeCdr(&sample, type);
    Append(&bytes_, {record, 0x00, static_cast<std::uint8_t>(cdr.size()),
                     static_cast<std::uint8_t>(cdr.size() >> 8)});
    Append(&bytes_, cdr);
  }
  void Cycle(std::uint8_t milliseconds) { Append(&bytes_, {3, milliseconds}); }
  void Command(handpick_CommandKind kind) {
    auto command = handpick::dds::MakeSample<handpick_OperatorCommand>("arm1");
    handpick::dds::SetText(command.station_id, "station-fuzz");
    command.session_id = 1'000;
    command.seq = ++seq_;
    command.kind = kind;
    command.speed_fraction = 1.0;
    Send(1, command, handpick_OperatorCommand_desc);
  }
  void Gesture(handpick_GestureKind kind) {
    auto gesture = handpick::dds::MakeSample<handpick_GestureEvent>("arm1");
    handpick::dds::SetText(gesture.station_id, "station-fuzz");
    gesture.session_id = 1'000;
    gesture.seq = ++seq_;
    gesture.kind = kind;
    gesture.position_m = {0.10, 0.30, 0.15};
    Send(2, gesture, handpick_GestureEvent_desc);
  }
  void Target(bool hand_present) {
    auto pose = handpick::dds::MakeSample<handpick_TargetPose>("arm1");
    pose.session_id = 1'000;
    pose.seq = ++target_seq_;
    pose.source_time_us = pose.capture_time_us = pose.send_time_us = pose.capture_mono_us =
        pose.send_mono_us = 1'000'000 + 10'000 * target_seq_;
    pose.position_m = {0.10, 0.30, 0.15};
    pose.hand_present = hand_present;
    pose.hand_frame_id = static_cast<long long>(target_seq_);
    Send(0, pose, handpick_TargetPose_desc);
  }
  const Bytes& bytes() const { return bytes_; }

 private:
  Bytes bytes_;
  std::uint64_t seq_ = 0;
  std::uint64_t target_seq_ = 0;
};

// Ready, tracking, a followed target, then a harvest gesture: the robot's whole intake path.
Bytes TrackingSession(bool harvest) {
  IntakeSession session;
  session.Command(handpick_CMD_PICKING_READY_MODE);
  for (int i = 0; i < 40; ++i) {
    session.Target(false);
    session.Cycle(100);
  }
  session.Command(handpick_CMD_TRACKING_ON);
  for (int i = 0; i < 40; ++i) {
    session.Target(true);
    session.Cycle(20);
  }
  if (harvest) session.Gesture(handpick_GESTURE_HARVEST);
  for (int i = 0; i < 40; ++i) session.Cycle(100);
  return session.bytes();
}

template <typename Sample>
void WriteTelemetrySeed(const fs::path& dir, std::uint8_t selector, const Sample& sample,
                        const dds_topic_descriptor_t& type) {
  const std::string name = type.m_typename;  // "handpick::JointState": the file is "JointState"
  WriteSeed(dir, name.substr(name.rfind(':') + 1),
            Prefixed(selector, Prefixed(0x00, handpick::fuzz::EncodeCdr(&sample, type))));
}

void WriteDdsSeeds(const fs::path& root) {
  WriteSeed(root / "robot_intake", "ready_tracking_follow", TrackingSession(false));
  WriteSeed(root / "robot_intake", "ready_tracking_harvest", TrackingSession(true));
  const fs::path dir = root / "station_telemetry";
  auto joints = handpick::dds::MakeSample<handpick_JointState>("arm1");
  joints.seq = 7;
  joints.joints[1] = {1.2, 0.1, 0.3, 41.0, 12.1, 1.25, 0, false};
  WriteTelemetrySeed(dir, 0, joints, handpick_JointState_desc);
  auto status = handpick::dds::MakeSample<handpick_RobotStatus>("arm1");
  status.mode = handpick_MODE_PICKING_READY;
  status.self_check_count = 1;
  handpick::dds::SetText(status.self_check[0].name, "communication");
  status.self_check[0].result = handpick_CHECK_PASSED;
  WriteTelemetrySeed(dir, 1, status, handpick_RobotStatus_desc);
  auto harvest = handpick::dds::MakeSample<handpick_HarvestEvent>("arm1");
  harvest.outcome = handpick_OUTCOME_ABORTED;
  handpick::dds::SetText(harvest.reason, "e-stop during the cut");
  WriteTelemetrySeed(dir, 2, harvest, handpick_HarvestEvent_desc);
  auto fault = handpick::dds::MakeSample<handpick_Fault>("arm1");
  fault.code = handpick_FAULT_SERVO_OVERLOAD;
  fault.joint_index = 2;
  handpick::dds::SetText(fault.text, "elbow overload: check for a jammed joint");
  WriteTelemetrySeed(dir, 3, fault, handpick_Fault_desc);
  auto pose = handpick::dds::MakeSample<handpick_TargetPose>("arm1");
  pose.position_m = {0.10, 0.30, 0.15};
  WriteTelemetrySeed(dir, 4, pose, handpick_TargetPose_desc);
  WriteTelemetrySeed(dir, 5, handpick::dds::MakeSample<handpick_GestureEvent>("arm1"),
                     handpick_GestureEvent_desc);
  WriteTelemetrySeed(dir, 6, handpick::dds::MakeSample<handpick_OperatorCommand>("arm1"),
                     handpick_OperatorCommand_desc);
  WriteTelemetrySeed(dir, 7, handpick::dds::MakeSample<handpick_HandFrameSample>("arm1"),
                     handpick_HandFrameSample_desc);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s CORPUS_ROOT (tests/fuzz/corpus)\n", argv[0]);
    return 2;
  }
  WriteDynamixelSeeds(argv[1]);
  WriteDdsSeeds(argv[1]);
  std::printf("seed corpora written under %s\n", argv[1]);
  return 0;
}

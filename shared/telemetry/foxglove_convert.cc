#include "shared/telemetry/foxglove_convert.h"

#include <cstdint>
#include <string>

#include "shared/dds/text_field.h"
#include "shared/dds/wire_version.h"
#include "shared/wire/proto_mirror.h"
#include "shared/wire/wire_enum_names.h"

namespace handpick::telemetry {

namespace {

foxglove::Log::Level LevelOf(handpick_FaultSeverity severity) {
  switch (severity) {
    case handpick_SEVERITY_INFO:
      return foxglove::Log::INFO;
    case handpick_SEVERITY_WARNING:
      return foxglove::Log::WARNING;
    case handpick_SEVERITY_ERROR:
      return foxglove::Log::ERROR;
    case handpick_SEVERITY_CRITICAL:
      return foxglove::Log::FATAL;
  }
  return foxglove::Log::UNKNOWN;
}

}  // namespace

void FaultLogInto(const handpick_Fault& fault, foxglove::Log* out) {
  out->Clear();
  constexpr std::int64_t kMicrosPerSecond = 1'000'000;
  out->mutable_timestamp()->set_seconds(fault.time_us / kMicrosPerSecond);
  out->mutable_timestamp()->set_nanos(static_cast<std::int32_t>(fault.time_us % kMicrosPerSecond) *
                                      1000);
  out->set_level(LevelOf(fault.severity));
  std::string* message = out->mutable_message();
  message->assign(wire::FaultCodeName(fault.code));
  message->append(fault.active ? " raised" : " cleared");
  if (fault.joint_index >= 0) {
    message->append(" (joint ").append(std::to_string(fault.joint_index)).append(")");
  }
  if (fault.text[0] != '\0') message->append(": ").append(dds::TextOf(fault.text));
  out->mutable_name()->assign("robot_server/").append(dds::TextOf(fault.robot_id));
}

void CompressedVideoInto(const handpick_CameraFrame& frame, std::string_view frame_prefix,
                         foxglove::CompressedVideo* out) {
  auto* stamp = out->mutable_timestamp();
  constexpr std::int64_t kMicrosPerSecond = 1'000'000;
  stamp->set_seconds(frame.capture_time_us / kMicrosPerSecond);
  stamp->set_nanos(static_cast<std::int32_t>(frame.capture_time_us % kMicrosPerSecond) * 1000);
  out->mutable_frame_id()->assign(frame_prefix).append("camera");
  out->mutable_data()->assign(reinterpret_cast<const char*>(frame.data._buffer),
                              frame.data._length);
  out->mutable_format()->assign(dds::TextOf(frame.format));
}

bool ContainsH264Idr(std::string_view annex_b) {
  constexpr int kIdrSlice = 5;
  for (std::size_t i = 0; i + 3 < annex_b.size(); ++i) {
    if (annex_b[i] == 0 && annex_b[i + 1] == 0 && annex_b[i + 2] == 1 &&
        (annex_b[i + 3] & 0x1f) == kIdrSlice) {
      return true;
    }
  }
  return false;
}

void CameraFrameFromVideo(const foxglove::CompressedVideo& in, std::uint64_t seq,
                          handpick_CameraFrame* out) {
  *out = handpick_CameraFrame{};
  const std::string_view frame_id = in.frame_id();
  dds::SetText(out->robot_id, frame_id.substr(0, frame_id.rfind('/')));
  out->wire_version = dds::kWireVersion;
  out->seq = seq;
  out->capture_time_us = in.timestamp().seconds() * 1'000'000 + in.timestamp().nanos() / 1000;
  out->keyframe = ContainsH264Idr(in.data());
  dds::SetText(out->format, in.format());
  wire::SetDataView(in.data(), out);
}

}  // namespace handpick::telemetry

#include "robot_server/camera/camera_signal_link.h"

#include "shared/dds/text_field.h"
#include "shared/dds/wall_clock.h"
#include "shared/dds/wire_version.h"
#include "shared/logging/logging.h"
#include "shared/wire/camera_signal.h"

namespace handpick::camera {
namespace {

handpick_CameraSignalKind KindOf(ToViewer kind) {
  switch (kind) {
    case ToViewer::kOffer:
      return handpick_SIGNAL_OFFER;
    case ToViewer::kIce:
      return handpick_SIGNAL_ICE;
    case ToViewer::kLeave:
      return handpick_SIGNAL_LEAVE;
  }
  return handpick_SIGNAL_LEAVE;
}

}  // namespace

CameraSignalLink::CameraSignalLink(const dds::Participant& participant, std::string robot_id)
    : robot_id_(std::move(robot_id)),
      reader_(participant, dds::ReaderOptions{.robot_id = robot_id_}),
      writer_(participant) {}

std::size_t CameraSignalLink::Poll(WebRtcViewers& viewers) {
  std::size_t taken = 0;
  for (;;) {
    auto result = reader_.Take();
    if (!result || result->empty()) break;
    for (const handpick_CameraSignal& signal : result->samples) {
      ++taken;
      if (signal.from_camera) continue;  // another camera of this robot id, or our own echo
      if (dds::CheckWireVersion(signal) != dds::WireCheck::kMatch) {
        logging::Get("webrtc")->warn("{}", dds::DescribeWireMismatch(signal));
        continue;
      }
      Dispatch(signal, viewers);
    }
  }
  return taken;
}

void CameraSignalLink::Dispatch(const handpick_CameraSignal& signal, WebRtcViewers& viewers) {
  const std::string text(dds::TextOf(signal.text));
  switch (signal.kind) {
    case handpick_SIGNAL_JOIN:
      viewers.Join(signal.viewer_id);
      break;
    case handpick_SIGNAL_ANSWER:
      viewers.Answer(signal.viewer_id, text);
      break;
    case handpick_SIGNAL_ICE:
      viewers.RemoteCandidate(signal.viewer_id, signal.mline_index, text);
      break;
    case handpick_SIGNAL_LEAVE:
      viewers.Leave(signal.viewer_id);
      break;
    case handpick_SIGNAL_OFFER:
      break;  // only cameras offer
  }
}

void CameraSignalLink::Send(const OutgoingSignal& signal) {
  const auto sample = wire::MakeCameraSignal(
      robot_id_, {.viewer_id = signal.viewer_id,
                  .seq = ++seq_,
                  .from_camera = true,
                  .kind = KindOf(signal.kind),
                  .mline_index = static_cast<std::uint16_t>(signal.mline_index),
                  .time_us = dds::WallClockMicros(),
                  .text = signal.text});
  if (!sample) {
    logging::Get("webrtc")->error("viewer {:x}: a {}-byte signal does not fit the wire's {} bytes",
                                  signal.viewer_id, signal.text.size(), wire::kMaxSignalText);
    return;
  }
  if (const dds::Status status = writer_.Write(*sample); !status.ok()) {
    logging::Get("webrtc")->warn("viewer {:x}: signal not sent: {}", signal.viewer_id,
                                 status.ToString());
  }
}

}  // namespace handpick::camera

#include "operator_station/console/video_relay.h"

#include "shared/app/thread_priority.h"
#include "shared/dds/text_field.h"
#include "shared/dds/wall_clock.h"
#include "shared/dds/wire_version.h"
#include "shared/logging/logging.h"
#include "shared/wire/camera_signal.h"
#include "shared/wire/sample_check.h"

namespace handpick::console {
namespace {

constexpr dds::WaitToken kSignalToken = 1;
constexpr dds::WaitToken kStopToken = 2;

}  // namespace

VideoRelay::VideoRelay(const dds::Participant& participant, std::string robot_id)
    : robot_id_(std::move(robot_id)),
      reader_(participant, dds::ReaderOptions{.robot_id = robot_id_}),
      writer_(participant),
      stop_(participant),
      wait_set_(participant),
      random_(std::random_device{}()) {
  wait_set_.AttachData(reader_.handle(), kSignalToken);
  wait_set_.AttachGuard(stop_, kStopToken);
  thread_ = std::thread(&VideoRelay::RelayLoop, this);
}

VideoRelay::~VideoRelay() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  (void)stop_.Trigger();
  thread_.join();
}

void VideoRelay::OnPageMessage(const web::ClientPtr& client, const VideoMessage& message) {
  std::uint64_t viewer_id = 0;
  std::uint64_t replaced = 0;  // the page's earlier viewer, when it joins again
  {
    std::lock_guard lock(mutex_);
    const auto current = viewer_of_page_.find(client.get());
    if (message.kind == handpick_SIGNAL_JOIN) {
      if (current != viewer_of_page_.end()) {
        replaced = current->second;
        pages_.erase(replaced);
      }
      do viewer_id = random_();
      while (viewer_id == 0 || pages_.contains(viewer_id));
      pages_[viewer_id] = client;
      viewer_of_page_[client.get()] = viewer_id;
    } else if (current != viewer_of_page_.end()) {
      viewer_id = current->second;
      if (message.kind == handpick_SIGNAL_LEAVE) {
        pages_.erase(viewer_id);
        viewer_of_page_.erase(current);
      }
    }
  }
  if (viewer_id == 0) {
    client->SendText(VideoJsonForPage(handpick_SIGNAL_LEAVE, "send a video join first", 0));
    return;
  }
  // The camera frees the old branch at once instead of waiting for its connection to fail (a
  // page re-joins after a cut; the old branch would count as a viewer and hold the bitrate).
  if (replaced != 0) ToCamera(replaced, {handpick_SIGNAL_LEAVE, "", 0});
  ToCamera(viewer_id, message);
}

void VideoRelay::OnPageClosed(const web::ClientPtr& client) {
  std::uint64_t viewer_id = 0;
  {
    std::lock_guard lock(mutex_);
    const auto current = viewer_of_page_.find(client.get());
    if (current == viewer_of_page_.end()) return;
    viewer_id = current->second;
    pages_.erase(viewer_id);
    viewer_of_page_.erase(current);
  }
  ToCamera(viewer_id, {handpick_SIGNAL_LEAVE, "", 0});
}

std::size_t VideoRelay::viewers() const {
  std::lock_guard lock(mutex_);
  return pages_.size();
}

void VideoRelay::RelayLoop() {
  app::LeaveRealtimeClass();  // video signalling yields to the control path
  for (;;) {
    {
      std::lock_guard lock(mutex_);
      if (stopping_) return;
    }
    (void)wait_set_.Wait(std::chrono::milliseconds(500));
    for (;;) {
      auto taken = reader_.Take();
      if (!taken || taken->empty()) break;
      for (const handpick_CameraSignal& signal : taken->samples) ToPage(signal);
    }
  }
}

void VideoRelay::ToPage(const handpick_CameraSignal& signal) {
  // Another version, an unknown kind or control characters: never relayed to a page.
  if (!signal.from_camera || wire::CheckSample(signal)) return;
  web::ClientPtr page;
  {
    std::lock_guard lock(mutex_);
    const auto it = pages_.find(signal.viewer_id);
    if (it == pages_.end()) return;  // another console's viewer, or a page already gone
    page = it->second;
    if (signal.kind == handpick_SIGNAL_LEAVE) {
      viewer_of_page_.erase(page.get());
      pages_.erase(it);
    }
  }
  page->SendText(VideoJsonForPage(signal.kind, dds::TextOf(signal.text), signal.mline_index));
}

void VideoRelay::ToCamera(std::uint64_t viewer_id, const VideoMessage& message) {
  std::uint64_t seq;
  {
    std::lock_guard lock(mutex_);
    seq = ++seq_;
  }
  const auto sample = wire::MakeCameraSignal(robot_id_, {.viewer_id = viewer_id,
                                                         .seq = seq,
                                                         .from_camera = false,
                                                         .kind = message.kind,
                                                         .mline_index = message.mline_index,
                                                         .time_us = dds::WallClockMicros(),
                                                         .text = message.text});
  if (!sample) return;  // the parser bounds the text, so only an over-long robot id lands here
  if (const dds::Status status = writer_.Write(*sample); !status.ok()) {
    logging::Get("console")->warn("video signal for viewer {:x} not sent: {}", viewer_id,
                                  status.ToString());
  }
}

}  // namespace handpick::console

// Relays the camera's WebRTC signalling between console pages (their WebSocket) and the camera
// process (DDS topic handpick_camera_signal, keyed by robot and viewer id). Each join of a page
// gets a new random viewer id chosen here, so a page can only ever speak for its own viewers.
// The video is send-only from the camera: a read-only dashboard's pages may watch it too.
// Its own thread waits on DDS; the web server's thread calls the On* methods.
#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <random>
#include <string>
#include <thread>

#include "handpick_camera_signal.h"
#include "operator_station/console/video_message.h"
#include "shared/dds/participant.h"
#include "shared/dds/reader.h"
#include "shared/dds/wait_set.h"
#include "shared/dds/writer.h"
#include "shared/web/web_server.h"

namespace handpick::console {

class VideoRelay {
 public:
  VideoRelay(const dds::Participant& participant, std::string robot_id);
  ~VideoRelay();
  VideoRelay(const VideoRelay&) = delete;
  VideoRelay& operator=(const VideoRelay&) = delete;

  // A page's video message: forwarded to the camera under the page's viewer id; an error text
  // goes back to the page.
  void OnPageMessage(const web::ClientPtr& client, const VideoMessage& message);
  // The page closed: the camera is told its viewer left.
  void OnPageClosed(const web::ClientPtr& client);
  // Pages watching now (joined and not left).
  std::size_t viewers() const;

 private:
  void RelayLoop();
  void ToPage(const handpick_CameraSignal& signal);
  void ToCamera(std::uint64_t viewer_id, const VideoMessage& message);

  std::string robot_id_;
  dds::Reader<handpick_CameraSignal> reader_;
  dds::Writer<handpick_CameraSignal> writer_;
  dds::GuardCondition stop_;
  dds::WaitSet wait_set_;

  mutable std::mutex mutex_;
  std::map<std::uint64_t, web::ClientPtr> pages_;        // viewer id -> its page
  std::map<const void*, std::uint64_t> viewer_of_page_;  // page -> its current viewer id
  std::mt19937_64 random_;
  std::uint64_t seq_ = 0;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace handpick::console

// The camera's live video to browsers over WebRTC: one webrtcbin branch per viewer, fed from
// an H.264 `tee` of any running GStreamer pipeline (the camera's encoder output, byte-stream,
// access units). Per viewer: tee ! queue (leaky) ! rtph264pay ! webrtcbin, send-only; the
// camera makes the offer, the viewer answers, candidates go both ways through `send` (the
// DDS signalling, camera_signal_link.h). A viewer is dropped when it leaves, when its
// connection fails, or when it has not connected within connect_timeout.
//
// Thread safety: every public method may be called from any thread; GStreamer's own threads
// call back into the class (offers, candidates, connection state) under the same mutex.
#pragma once

#include <gst/gst.h>

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "robot_server/camera/loss_based_bitrate.h"

namespace handpick::camera {

// What the camera tells a viewer (the DDS CameraSignal kinds it sends).
enum class ToViewer { kOffer, kIce, kLeave };

// One outgoing signal: kind, text (SDP, candidate, or the reason of a leave), m-line index.
struct OutgoingSignal {
  std::uint64_t viewer_id = 0;
  ToViewer kind = ToViewer::kOffer;
  std::string text;
  unsigned mline_index = 0;
};

struct WebRtcViewerOptions {
  std::string stun_url;  // "stun:host:port" or empty
  std::string turn_url;  // "turn:host:port[?transport=..]" or empty
  std::string turn_username;
  std::string turn_credential;
  std::size_t max_viewers = 8;
  std::chrono::milliseconds connect_timeout{10'000};
};

// Counts for status lines and tests.
struct ViewerCounts {
  std::size_t viewers = 0;    // branches attached now
  std::size_t connected = 0;  // of them, with the peer connection "connected"
  std::uint64_t joined = 0;   // viewers ever added
  std::uint64_t dropped = 0;  // removed for a failure or timeout (not by their own leave)
};

class WebRtcViewers {
 public:
  using SendSignal = std::function<void(const OutgoingSignal&)>;

  // `pipeline` holds `tee`; both stay owned by the caller and must outlive this object.
  WebRtcViewers(GstElement* pipeline, GstElement* tee, WebRtcViewerOptions options,
                SendSignal send);
  ~WebRtcViewers();
  WebRtcViewers(const WebRtcViewers&) = delete;
  WebRtcViewers& operator=(const WebRtcViewers&) = delete;

  // A viewer asks for the video: a branch is attached and an offer follows through `send`.
  // An id already attached is restarted (a page that re-joins). Over max_viewers: refused
  // with a leave. Returns false when refused or when the branch could not be built.
  bool Join(std::uint64_t viewer_id);
  // The viewer's SDP answer, and its ICE candidates; unknown viewers are ignored.
  void Answer(std::uint64_t viewer_id, const std::string& sdp);
  void RemoteCandidate(std::uint64_t viewer_id, unsigned mline_index, const std::string& candidate);
  // The viewer left: its branch is removed without a leave being sent.
  void Leave(std::uint64_t viewer_id);
  // Drops viewers whose connection failed or never came up in time; call periodically.
  void DropStale(std::chrono::steady_clock::time_point now);

  ViewerCounts counts() const;

  // Asks every connected viewer's webrtcbin for its statistics (answered on GStreamer's
  // thread); the newest receiver report of each is kept for ReceiverReports. Never blocks.
  void RequestReceiverReports();
  // The connected viewers, each with its newest receiver report (sequence 0: none yet).
  std::vector<ViewerReport> ReceiverReports() const;

  struct Viewer;  // one branch; defined in the .cc

 private:
  friend struct ViewerCallbacks;
  std::shared_ptr<Viewer> Find(std::uint64_t viewer_id) const;
  void Detach(std::uint64_t viewer_id, const std::string& reason, bool tell_viewer);
  void Send(const OutgoingSignal& signal) const;

  GstElement* pipeline_;
  GstElement* tee_;
  WebRtcViewerOptions options_;
  SendSignal send_;
  mutable std::mutex mutex_;
  std::map<std::uint64_t, std::shared_ptr<Viewer>> viewers_;
  std::uint64_t joined_ = 0;
  std::uint64_t dropped_ = 0;
};

// "turn://user:pass@host:port?..." as webrtcbin's turn-server property wants it, from the
// browser-style url ("turn:host:port?...") and credentials (percent-encoded). Pure.
std::string WebRtcBinTurnUri(const std::string& url, const std::string& username,
                             const std::string& credential);
// "stun://host:port" from "stun:host:port". Pure.
std::string WebRtcBinStunUri(const std::string& url);

}  // namespace handpick::camera

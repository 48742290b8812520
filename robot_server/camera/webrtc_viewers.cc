#include "robot_server/camera/webrtc_viewers.h"

#define GST_USE_UNSTABLE_API  // webrtc's headers ask for it; the API is stable since 1.16
#include <gst/sdp/sdp.h>
#include <gst/video/video.h>
#include <gst/webrtc/webrtc.h>

#include <future>
#include <iomanip>
#include <optional>
#include <sstream>

#include "shared/logging/logging.h"

namespace handpick::camera {

struct WebRtcViewers::Viewer {
  std::uint64_t id = 0;
  GstElement* queue = nullptr;
  GstElement* pay = nullptr;
  GstElement* webrtc = nullptr;
  GstPad* tee_pad = nullptr;
  std::chrono::steady_clock::time_point joined_at;
  GstWebRTCPeerConnectionState state = GST_WEBRTC_PEER_CONNECTION_STATE_NEW;
  bool ever_connected = false;
  // The newest receiver report, written on webrtcbin's thread (its own lock: the answer may
  // come after the viewer left its owner).
  mutable std::mutex report_mutex;
  ViewerReport report;
};

// What a GStreamer callback needs to find its viewer again: the viewer may be gone by then.
struct ViewerCallbacks {
  WebRtcViewers* owner;
  std::uint64_t viewer_id;

  static void Delete(gpointer data, GClosure* = nullptr) {
    delete static_cast<ViewerCallbacks*>(data);
  }
  static void OnNegotiationNeeded(GstElement* webrtc, gpointer data);
  static void OnOfferCreated(GstPromise* promise, gpointer data);
  static void OnIceCandidate(GstElement*, guint mline, gchar* candidate, gpointer data);
  static void OnConnectionState(GstElement* webrtc, GParamSpec*, gpointer data);
};

namespace {

constexpr int kPayloadType = 96;

std::shared_ptr<spdlog::logger> Log() { return logging::Get("webrtc"); }

std::string PercentEncoded(const std::string& text) {
  std::ostringstream out;
  for (const unsigned char c : text) {
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~') {
      out << c;
    } else {
      out << '%' << std::uppercase << std::hex << std::setw(2) << std::setfill('0')
          << static_cast<int>(c);
    }
  }
  return out.str();
}

GstElement* MakeElement(const char* factory) {
  GstElement* element = gst_element_factory_make(factory, nullptr);
  if (element == nullptr) {
    Log()->error(
        "GStreamer element '{}' is missing: install gstreamer1.0-plugins-bad (webrtcbin), "
        "-good (rtph264pay) and gstreamer1.0-nice",
        factory);
  }
  return element;
}

// queue ! rtph264pay ! webrtcbin of one viewer, not yet in the pipeline.
bool MakeBranch(WebRtcViewers::Viewer& viewer, const WebRtcViewerOptions& options) {
  viewer.queue = MakeElement("queue");
  viewer.pay = MakeElement("rtph264pay");
  viewer.webrtc = MakeElement("webrtcbin");
  if (!viewer.queue || !viewer.pay || !viewer.webrtc) return false;
  // A slow viewer loses frames instead of holding back the encoder and the other viewers.
  g_object_set(viewer.queue, "leaky", 2 /* downstream */, "max-size-buffers", 0u, "max-size-bytes",
               0u, "max-size-time", guint64{200} * GST_MSECOND, nullptr);
  // SPS/PPS before every key frame (a viewer decodes from its first one), no aggregation delay.
  g_object_set(viewer.pay, "config-interval", -1, "pt", kPayloadType, nullptr);
  gst_util_set_object_arg(G_OBJECT(viewer.pay), "aggregate-mode", "zero-latency");
  gst_util_set_object_arg(G_OBJECT(viewer.webrtc), "bundle-policy", "max-bundle");
  if (!options.stun_url.empty()) {
    g_object_set(viewer.webrtc, "stun-server", WebRtcBinStunUri(options.stun_url).c_str(), nullptr);
  }
  if (!options.turn_url.empty()) {
    const std::string turn =
        WebRtcBinTurnUri(options.turn_url, options.turn_username, options.turn_credential);
    g_object_set(viewer.webrtc, "turn-server", turn.c_str(), nullptr);
  }
  return true;
}

// Asks the encoder upstream of `element` for a key frame, so a new viewer does not wait a GOP.
void RequestKeyFrame(GstElement* element) {
  GstPad* sink = gst_element_get_static_pad(element, "sink");
  gst_pad_push_event(sink,
                     gst_video_event_new_upstream_force_key_unit(GST_CLOCK_TIME_NONE, TRUE, 0));
  gst_object_unref(sink);
}

// Unlinks `tee_pad` from its branch once no buffer is passing through it.
void UnlinkWhenIdle(GstPad* tee_pad) {
  auto unlinked = std::make_shared<std::promise<void>>();
  auto* holder = new std::shared_ptr<std::promise<void>>(unlinked);
  gst_pad_add_probe(
      tee_pad, GST_PAD_PROBE_TYPE_IDLE,
      [](GstPad* pad, GstPadProbeInfo*, gpointer data) {
        if (GstPad* peer = gst_pad_get_peer(pad)) {
          gst_pad_unlink(pad, peer);
          gst_object_unref(peer);
        }
        (*static_cast<std::shared_ptr<std::promise<void>>*>(data))->set_value();
        return GST_PAD_PROBE_REMOVE;
      },
      holder,
      [](gpointer data) { delete static_cast<std::shared_ptr<std::promise<void>>*>(data); });
  if (unlinked->get_future().wait_for(std::chrono::seconds(2)) != std::future_status::ready) {
    Log()->warn("tee pad stayed busy for 2 s; unlinking the viewer's branch anyway");
    if (GstPad* peer = gst_pad_get_peer(tee_pad)) {
      gst_pad_unlink(tee_pad, peer);
      gst_object_unref(peer);
    }
  }
}

// A number field of a statistics structure, whatever integer or floating type it has.
std::optional<double> NumberField(const GstStructure* stats, const char* name) {
  const GValue* value = gst_structure_get_value(stats, name);
  if (value == nullptr) return std::nullopt;
  GValue as_double = G_VALUE_INIT;
  g_value_init(&as_double, G_TYPE_DOUBLE);
  if (!g_value_type_transformable(G_VALUE_TYPE(value), G_TYPE_DOUBLE) ||
      !g_value_transform(value, &as_double)) {
    return std::nullopt;
  }
  return g_value_get_double(&as_double);
}

// The receiver report ("remote-inbound-rtp") in webrtcbin's get-stats reply, or nullopt when
// the viewer has sent none yet.
std::optional<ReceiverReport> RemoteInboundReport(const GstStructure* reply) {
  std::optional<ReceiverReport> found;
  const int fields = gst_structure_n_fields(reply);
  for (int i = 0; i < fields && !found; ++i) {
    const GValue* value = gst_structure_get_value(reply, gst_structure_nth_field_name(reply, i));
    if (value == nullptr || !GST_VALUE_HOLDS_STRUCTURE(value)) continue;
    const GstStructure* stats = gst_value_get_structure(value);
    GstWebRTCStatsType type;
    if (!gst_structure_get_enum(stats, "type", GST_TYPE_WEBRTC_STATS_TYPE,
                                reinterpret_cast<gint*>(&type)) ||
        type != GST_WEBRTC_STATS_REMOTE_INBOUND_RTP) {
      continue;
    }
    const auto fraction = NumberField(stats, "fraction-lost");
    if (!fraction) continue;  // no report block yet
    found =
        ReceiverReport{*fraction, NumberField(stats, "jitter").value_or(0),
                       static_cast<std::int64_t>(NumberField(stats, "packets-lost").value_or(0)),
                       NumberField(stats, "round-trip-time").value_or(0)};
  }
  return found;
}

bool SameReport(const ReceiverReport& a, const ReceiverReport& b) {
  return a.fraction_lost == b.fraction_lost && a.packets_lost == b.packets_lost &&
         a.jitter_s == b.jitter_s && a.round_trip_s == b.round_trip_s;
}

// get-stats' answer: keeps the report when it is a new one (statistics are asked for more
// often than a browser sends its reports, about once a second).
void OnStats(GstPromise* promise, gpointer data) {
  const auto viewer = static_cast<std::weak_ptr<WebRtcViewers::Viewer>*>(data)->lock();
  const GstStructure* reply = gst_promise_wait(promise) == GST_PROMISE_RESULT_REPLIED
                                  ? gst_promise_get_reply(promise)
                                  : nullptr;
  const auto report = reply != nullptr ? RemoteInboundReport(reply) : std::nullopt;
  if (viewer && report) {
    std::lock_guard lock(viewer->report_mutex);
    if (viewer->report.sequence == 0 || !SameReport(viewer->report.report, *report)) {
      viewer->report.report = *report;
      ++viewer->report.sequence;
    }
  }
  gst_promise_unref(promise);  // frees `data`
}

const char* StateName(GstWebRTCPeerConnectionState state) {
  switch (state) {
    case GST_WEBRTC_PEER_CONNECTION_STATE_NEW:
      return "new";
    case GST_WEBRTC_PEER_CONNECTION_STATE_CONNECTING:
      return "connecting";
    case GST_WEBRTC_PEER_CONNECTION_STATE_CONNECTED:
      return "connected";
    case GST_WEBRTC_PEER_CONNECTION_STATE_DISCONNECTED:
      return "disconnected";
    case GST_WEBRTC_PEER_CONNECTION_STATE_FAILED:
      return "failed";
    case GST_WEBRTC_PEER_CONNECTION_STATE_CLOSED:
      return "closed";
  }
  return "unknown";
}

}  // namespace

std::string WebRtcBinStunUri(const std::string& url) {
  const std::string rest = url.rfind("stun:", 0) == 0 ? url.substr(5) : url;
  return "stun://" + rest;
}

std::string WebRtcBinTurnUri(const std::string& url, const std::string& username,
                             const std::string& credential) {
  const bool tls = url.rfind("turns:", 0) == 0;
  const std::string rest = url.substr(url.find(':') + 1);
  return std::string(tls ? "turns://" : "turn://") + PercentEncoded(username) + ":" +
         PercentEncoded(credential) + "@" + rest;
}

void ViewerCallbacks::OnNegotiationNeeded(GstElement* webrtc, gpointer data) {
  // Send-only: the viewer's page gets video and can send none back.
  GstWebRTCRTPTransceiver* transceiver = nullptr;
  g_signal_emit_by_name(webrtc, "get-transceiver", 0, &transceiver);
  if (transceiver != nullptr) {
    g_object_set(transceiver, "direction", GST_WEBRTC_RTP_TRANSCEIVER_DIRECTION_SENDONLY, "do-nack",
                 TRUE, nullptr);
    gst_object_unref(transceiver);
  }
  auto* context = new ViewerCallbacks(*static_cast<ViewerCallbacks*>(data));
  GstPromise* promise = gst_promise_new_with_change_func(
      &ViewerCallbacks::OnOfferCreated, context, [](gpointer p) { ViewerCallbacks::Delete(p); });
  g_signal_emit_by_name(webrtc, "create-offer", nullptr, promise);
}

void ViewerCallbacks::OnOfferCreated(GstPromise* promise, gpointer data) {
  const ViewerCallbacks context = *static_cast<ViewerCallbacks*>(data);
  GstWebRTCSessionDescription* offer = nullptr;
  if (gst_promise_wait(promise) == GST_PROMISE_RESULT_REPLIED) {
    gst_structure_get(gst_promise_get_reply(promise), "offer", GST_TYPE_WEBRTC_SESSION_DESCRIPTION,
                      &offer, nullptr);
  }
  gst_promise_unref(promise);  // frees `data`
  const auto viewer = context.owner->Find(context.viewer_id);
  if (offer == nullptr || !viewer) {
    if (offer == nullptr) Log()->error("viewer {:x}: webrtcbin made no offer", context.viewer_id);
    if (offer != nullptr) gst_webrtc_session_description_free(offer);
    return;
  }
  g_signal_emit_by_name(viewer->webrtc, "set-local-description", offer, nullptr);
  gchar* sdp = gst_sdp_message_as_text(offer->sdp);
  context.owner->Send({context.viewer_id, ToViewer::kOffer, sdp, 0});
  g_free(sdp);
  gst_webrtc_session_description_free(offer);
}

void ViewerCallbacks::OnIceCandidate(GstElement*, guint mline, gchar* candidate, gpointer data) {
  const auto* context = static_cast<ViewerCallbacks*>(data);
  context->owner->Send({context->viewer_id, ToViewer::kIce, candidate, mline});
}

void ViewerCallbacks::OnConnectionState(GstElement* webrtc, GParamSpec*, gpointer data) {
  const auto* context = static_cast<ViewerCallbacks*>(data);
  GstWebRTCPeerConnectionState state;
  g_object_get(webrtc, "connection-state", &state, nullptr);
  Log()->info("viewer {:x}: connection {}", context->viewer_id, StateName(state));
  const auto viewer = context->owner->Find(context->viewer_id);
  if (!viewer) return;
  {
    std::lock_guard lock(context->owner->mutex_);
    viewer->state = state;
    viewer->ever_connected |= state == GST_WEBRTC_PEER_CONNECTION_STATE_CONNECTED;
  }
  if (state == GST_WEBRTC_PEER_CONNECTION_STATE_CONNECTED) RequestKeyFrame(viewer->queue);
}

WebRtcViewers::WebRtcViewers(GstElement* pipeline, GstElement* tee, WebRtcViewerOptions options,
                             SendSignal send)
    : pipeline_(pipeline), tee_(tee), options_(std::move(options)), send_(std::move(send)) {}

WebRtcViewers::~WebRtcViewers() {
  std::vector<std::uint64_t> ids;
  {
    std::lock_guard lock(mutex_);
    for (const auto& [id, viewer] : viewers_) ids.push_back(id);
  }
  for (const std::uint64_t id : ids) Detach(id, "the camera is stopping", true);
}

bool WebRtcViewers::Join(std::uint64_t viewer_id) {
  if (Find(viewer_id)) Detach(viewer_id, "re-joined", false);
  {
    std::lock_guard lock(mutex_);
    if (viewers_.size() >= options_.max_viewers) {
      Log()->warn("viewer {:x} refused: {} viewers already", viewer_id, viewers_.size());
      Send({viewer_id, ToViewer::kLeave,
            "the camera serves " + std::to_string(options_.max_viewers) +
                " viewers at most (webrtc.max_viewers); close another page"});
      return false;
    }
  }
  auto viewer = std::make_shared<Viewer>();
  viewer->id = viewer_id;
  viewer->joined_at = std::chrono::steady_clock::now();
  if (!MakeBranch(*viewer, options_)) {
    for (GstElement* e : {viewer->queue, viewer->pay, viewer->webrtc})
      if (e) gst_object_unref(e);
    Send({viewer_id, ToViewer::kLeave, "the camera cannot build a WebRTC branch (see its log)"});
    return false;
  }
  auto connect = [&](const char* signal, GCallback callback) {
    g_signal_connect_data(viewer->webrtc, signal, callback, new ViewerCallbacks{this, viewer_id},
                          &ViewerCallbacks::Delete, GConnectFlags{});
  };
  connect("on-negotiation-needed", G_CALLBACK(&ViewerCallbacks::OnNegotiationNeeded));
  connect("on-ice-candidate", G_CALLBACK(&ViewerCallbacks::OnIceCandidate));
  connect("notify::connection-state", G_CALLBACK(&ViewerCallbacks::OnConnectionState));
  {
    std::lock_guard lock(mutex_);
    viewers_[viewer_id] = viewer;
    ++joined_;
  }
  gst_bin_add_many(GST_BIN(pipeline_), viewer->queue, viewer->pay, viewer->webrtc, nullptr);
  if (!gst_element_link_many(viewer->queue, viewer->pay, viewer->webrtc, nullptr)) {
    Detach(viewer_id, "the camera could not link its WebRTC branch", true);
    return false;
  }
  for (GstElement* e : {viewer->webrtc, viewer->pay, viewer->queue})
    gst_element_sync_state_with_parent(e);
  viewer->tee_pad = gst_element_request_pad_simple(tee_, "src_%u");
  GstPad* queue_sink = gst_element_get_static_pad(viewer->queue, "sink");
  const GstPadLinkReturn linked = gst_pad_link(viewer->tee_pad, queue_sink);
  gst_object_unref(queue_sink);
  if (linked != GST_PAD_LINK_OK) {
    Detach(viewer_id, "the camera's H.264 tee refused a new branch", true);
    return false;
  }
  Log()->info("viewer {:x} joined ({} now)", viewer_id, counts().viewers);
  return true;
}

void WebRtcViewers::Answer(std::uint64_t viewer_id, const std::string& sdp) {
  const auto viewer = Find(viewer_id);
  if (!viewer) return;
  GstSDPMessage* message = nullptr;
  gst_sdp_message_new_from_text(sdp.c_str(), &message);
  if (message == nullptr || gst_sdp_message_medias_len(message) == 0) {
    if (message) gst_sdp_message_free(message);
    Detach(viewer_id, "the viewer's answer is not SDP with a media section", true);
    return;
  }
  GstWebRTCSessionDescription* answer =
      gst_webrtc_session_description_new(GST_WEBRTC_SDP_TYPE_ANSWER, message);  // takes message
  g_signal_emit_by_name(viewer->webrtc, "set-remote-description", answer, nullptr);
  gst_webrtc_session_description_free(answer);
}

void WebRtcViewers::RemoteCandidate(std::uint64_t viewer_id, unsigned mline_index,
                                    const std::string& candidate) {
  const auto viewer = Find(viewer_id);
  if (!viewer || candidate.empty()) return;  // empty: the viewer's end of candidates
  g_signal_emit_by_name(viewer->webrtc, "add-ice-candidate", mline_index, candidate.c_str());
}

void WebRtcViewers::Leave(std::uint64_t viewer_id) { Detach(viewer_id, "left", false); }

void WebRtcViewers::DropStale(std::chrono::steady_clock::time_point now) {
  std::vector<std::pair<std::uint64_t, std::string>> stale;
  {
    std::lock_guard lock(mutex_);
    for (const auto& [id, viewer] : viewers_) {
      if (viewer->state == GST_WEBRTC_PEER_CONNECTION_STATE_FAILED ||
          viewer->state == GST_WEBRTC_PEER_CONNECTION_STATE_CLOSED) {
        stale.emplace_back(id, std::string("connection ") + StateName(viewer->state));
      } else if (!viewer->ever_connected && now - viewer->joined_at > options_.connect_timeout) {
        stale.emplace_back(id, "not connected within " +
                                   std::to_string(options_.connect_timeout.count()) +
                                   " ms (webrtc.connect_timeout_ms): no route between the "
                                   "peers? configure a STUN or TURN server");
      }
    }
    dropped_ += stale.size();
  }
  for (const auto& [id, reason] : stale) Detach(id, reason, true);
}

ViewerCounts WebRtcViewers::counts() const {
  std::lock_guard lock(mutex_);
  ViewerCounts counts{viewers_.size(), 0, joined_, dropped_};
  for (const auto& [id, viewer] : viewers_)
    counts.connected += viewer->state == GST_WEBRTC_PEER_CONNECTION_STATE_CONNECTED;
  return counts;
}

void WebRtcViewers::RequestReceiverReports() {
  std::vector<std::shared_ptr<Viewer>> connected;
  {
    std::lock_guard lock(mutex_);
    for (const auto& [id, viewer] : viewers_)
      if (viewer->state == GST_WEBRTC_PEER_CONNECTION_STATE_CONNECTED) connected.push_back(viewer);
  }
  for (const auto& viewer : connected) {
    GstPromise* promise = gst_promise_new_with_change_func(
        &OnStats, new std::weak_ptr<Viewer>(viewer),
        [](gpointer p) { delete static_cast<std::weak_ptr<Viewer>*>(p); });
    g_signal_emit_by_name(viewer->webrtc, "get-stats", nullptr, promise);
  }
}

std::vector<ViewerReport> WebRtcViewers::ReceiverReports() const {
  std::vector<ViewerReport> reports;
  std::lock_guard lock(mutex_);
  for (const auto& [id, viewer] : viewers_) {
    if (viewer->state != GST_WEBRTC_PEER_CONNECTION_STATE_CONNECTED) continue;
    std::lock_guard report_lock(viewer->report_mutex);
    reports.push_back(viewer->report);
    reports.back().viewer_id = id;
  }
  return reports;
}

std::shared_ptr<WebRtcViewers::Viewer> WebRtcViewers::Find(std::uint64_t viewer_id) const {
  std::lock_guard lock(mutex_);
  const auto it = viewers_.find(viewer_id);
  return it == viewers_.end() ? nullptr : it->second;
}

// Outside the mutex: stopping webrtcbin joins its threads, which may be waiting for it.
void WebRtcViewers::Detach(std::uint64_t viewer_id, const std::string& reason, bool tell_viewer) {
  std::shared_ptr<Viewer> viewer;
  {
    std::lock_guard lock(mutex_);
    const auto it = viewers_.find(viewer_id);
    if (it == viewers_.end()) return;
    viewer = it->second;
    viewers_.erase(it);
  }
  if (viewer->tee_pad != nullptr) {
    UnlinkWhenIdle(viewer->tee_pad);
    gst_element_release_request_pad(tee_, viewer->tee_pad);
    gst_object_unref(viewer->tee_pad);
  }
  // Downstream first: webrtcbin holds a push blocked until it is connected, and stopping the
  // queue before it would wait for that push forever.
  for (GstElement* e : {viewer->webrtc, viewer->pay, viewer->queue}) {
    gst_element_set_state(e, GST_STATE_NULL);
    gst_bin_remove(GST_BIN(pipeline_), e);
  }
  Log()->info("viewer {:x} removed: {}", viewer_id, reason);
  if (tell_viewer) Send({viewer_id, ToViewer::kLeave, reason, 0});
}

void WebRtcViewers::Send(const OutgoingSignal& signal) const {
  if (send_) send_(signal);
}

}  // namespace handpick::camera

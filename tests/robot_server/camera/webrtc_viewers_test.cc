// WebRtcViewers on a real GStreamer pipeline (videotestsrc ! x264enc ! h264parse ! tee) with
// real webrtcbin elements: offers on join (send-only H.264), the viewer limit, leaves and the
// connect timeout. The browser side is tested in camera_view_test.
#include "robot_server/camera/webrtc_viewers.h"

#include <gtest/gtest.h>

#include <condition_variable>
#include <thread>

namespace handpick::camera {
namespace {

using namespace std::chrono_literals;

class WebRtcViewersTest : public ::testing::Test {
 protected:
  void SetUp() override {
    gst_init(nullptr, nullptr);
    GError* error = nullptr;
    pipeline_ = gst_parse_launch(
        "videotestsrc is-live=true ! video/x-raw,width=320,height=240,framerate=30/1 ! "
        "x264enc tune=zerolatency speed-preset=ultrafast bframes=0 key-int-max=30 ! "
        "video/x-h264,profile=constrained-baseline ! h264parse ! tee name=h264 "
        "allow-not-linked=true",
        &error);
    if (pipeline_ == nullptr) GTEST_SKIP() << "no x264enc/h264parse: " << error->message;
    tee_ = gst_bin_get_by_name(GST_BIN(pipeline_), "h264");
    gst_element_set_state(pipeline_, GST_STATE_PLAYING);
  }
  void TearDown() override {
    viewers_.reset();
    if (pipeline_ == nullptr) return;
    gst_element_set_state(pipeline_, GST_STATE_NULL);
    gst_object_unref(tee_);
    gst_object_unref(pipeline_);
  }

  void MakeViewers(WebRtcViewerOptions options) {
    viewers_ = std::make_unique<WebRtcViewers>(pipeline_, tee_, options,
                                               [this](const OutgoingSignal& signal) {
                                                 std::lock_guard lock(mutex_);
                                                 sent_.push_back(signal);
                                                 arrived_.notify_all();
                                               });
  }

  // The first signal of `kind` to `viewer`, waiting up to 10 s.
  std::optional<OutgoingSignal> WaitFor(std::uint64_t viewer, ToViewer kind) {
    std::unique_lock lock(mutex_);
    std::optional<OutgoingSignal> found;
    arrived_.wait_for(lock, 10s, [&] {
      for (const auto& s : sent_)
        if (s.viewer_id == viewer && s.kind == kind) found = s;
      return found.has_value();
    });
    return found;
  }

  GstElement* pipeline_ = nullptr;
  GstElement* tee_ = nullptr;
  std::unique_ptr<WebRtcViewers> viewers_;
  std::mutex mutex_;
  std::condition_variable arrived_;
  std::vector<OutgoingSignal> sent_;
};

TEST_F(WebRtcViewersTest, AJoinGetsASendOnlyH264OfferAndCandidates) {
  MakeViewers({});
  ASSERT_TRUE(viewers_->Join(7));
  const auto offer = WaitFor(7, ToViewer::kOffer);
  ASSERT_TRUE(offer) << "no offer within 10 s";
  EXPECT_NE(offer->text.find("H264/90000"), std::string::npos) << offer->text;
  EXPECT_NE(offer->text.find("a=sendonly"), std::string::npos) << offer->text;
  EXPECT_NE(offer->text.find("profile-level-id=42"), std::string::npos)
      << "not constrained baseline, which every browser decodes: " << offer->text;
  EXPECT_TRUE(WaitFor(7, ToViewer::kIce)) << "no host candidate gathered";
  EXPECT_EQ(viewers_->counts().viewers, 1u);
}

TEST_F(WebRtcViewersTest, ViewersBeyondTheLimitAreToldWhy) {
  MakeViewers({.max_viewers = 2});
  EXPECT_TRUE(viewers_->Join(1));
  EXPECT_TRUE(viewers_->Join(2));
  EXPECT_FALSE(viewers_->Join(3));
  const auto refused = WaitFor(3, ToViewer::kLeave);
  ASSERT_TRUE(refused);
  EXPECT_NE(refused->text.find("max_viewers"), std::string::npos) << refused->text;
  viewers_->Leave(1);
  EXPECT_EQ(viewers_->counts().viewers, 1u);
  EXPECT_TRUE(viewers_->Join(3)) << "a freed place is not given to the next viewer";
  EXPECT_EQ(viewers_->counts().joined, 3u);
}

TEST_F(WebRtcViewersTest, AViewerThatNeverConnectsIsDroppedAfterTheTimeout) {
  MakeViewers({.connect_timeout = 1000ms});
  ASSERT_TRUE(viewers_->Join(9));
  viewers_->DropStale(std::chrono::steady_clock::now());
  EXPECT_EQ(viewers_->counts().viewers, 1u) << "dropped before its timeout";
  viewers_->DropStale(std::chrono::steady_clock::now() + 1500ms);
  EXPECT_EQ(viewers_->counts().viewers, 0u);
  EXPECT_EQ(viewers_->counts().dropped, 1u);
  const auto leave = WaitFor(9, ToViewer::kLeave);
  ASSERT_TRUE(leave);
  EXPECT_NE(leave->text.find("STUN or TURN"), std::string::npos) << leave->text;
}

TEST_F(WebRtcViewersTest, ARejoinReplacesTheViewersBranch) {
  MakeViewers({});
  ASSERT_TRUE(viewers_->Join(5));
  ASSERT_TRUE(viewers_->Join(5));
  EXPECT_EQ(viewers_->counts().viewers, 1u);
  EXPECT_EQ(viewers_->counts().joined, 2u);
}

TEST_F(WebRtcViewersTest, AnAnswerThatIsNotSdpDropsTheViewer) {
  MakeViewers({});
  ASSERT_TRUE(viewers_->Join(4));
  viewers_->Answer(4, "hello");
  EXPECT_EQ(viewers_->counts().viewers, 0u);
  const auto leave = WaitFor(4, ToViewer::kLeave);
  ASSERT_TRUE(leave);
  EXPECT_NE(leave->text.find("not SDP"), std::string::npos) << leave->text;
}

TEST(WebRtcBinUris, TurnCredentialsArePercentEncodedIntoTheUri) {
  EXPECT_EQ(WebRtcBinTurnUri("turn:relay.lan:3478?transport=udp", "pi", "p@ss:w/rd"),
            "turn://pi:p%40ss%3Aw%2Frd@relay.lan:3478?transport=udp");
  EXPECT_EQ(WebRtcBinTurnUri("turns:relay.lan", "u", "c"), "turns://u:c@relay.lan");
  EXPECT_EQ(WebRtcBinStunUri("stun:stun.lan:3478"), "stun://stun.lan:3478");
}

}  // namespace
}  // namespace handpick::camera

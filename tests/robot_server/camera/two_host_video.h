// The camera's video across the two-host link of tests/network: handpick-camera --test-source
// in the robot's network namespace, the read-only dashboard and headless Chromium
// (tests/js/camera_view.mjs) in the operator's, joined by a veth pair that LinkImpairment
// makes lossy, slow or cut. A handpick-monitor beside the camera records its status as
// published (bitrate, state), over no impaired link.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tests/robot_server/camera/camera_rig.h"
#include "tests/network/link_impairment.h"
#include "tests/network/monitor_feed.h"
#include "tests/network/namespace_pair.h"

namespace handpick::camera_testing {

class TwoHostVideo {
 public:
  // The namespaces for `test_case` (throws std::runtime_error when they cannot be made).
  TwoHostVideo(int test_case, const std::string& robot_id);
  ~TwoHostVideo();

  // The camera with `camera_config` (pbtxt text) on the robot's host, and its status feed;
  // throws std::runtime_error when it does not report STREAMING within 30 s.
  void StartCamera(const std::string& camera_config);
  // The dashboard in the operator's namespace (its URL printed); `monitor_flags` go before
  // the subcommand (e.g. --config FILE).
  Dashboard StartDashboard(const std::vector<std::string>& monitor_flags = {});
  // node tests/js/camera_view.mjs `args` in the operator's namespace.
  std::unique_ptr<ChildProcess> StartBrowser(const std::vector<std::string>& args);
  // Any program on the operator's host (a TURN server).
  std::unique_ptr<ChildProcess> StartOnOperatorHost(const std::string& program,
                                                    const std::vector<std::string>& args);
  const std::string& operator_address() const { return net_->operator_address(); }

  network_testing::LinkImpairment& link() { return *link_; }
  // The camera's status samples (JSON, as handpick-monitor echo prints them).
  network_testing::MonitorFeed& camera_status() { return *status_; }
  ChildProcess& camera() { return *camera_; }

 private:
  std::vector<std::string> DdsArgs(bool on_robot_host) const;

  std::unique_ptr<network_testing::NamespacePair> net_;
  std::unique_ptr<network_testing::LinkImpairment> link_;
  std::uint32_t domain_ = 0;
  std::string robot_id_;
  std::unique_ptr<ChildProcess> camera_;
  std::unique_ptr<network_testing::MonitorFeed> status_;
};

// The mean of `field` over the camera's status samples with time_us in [from_us, to_us)
// while it streamed; 0 when there are none.
double MeanStatusField(const std::vector<nlohmann::json>& statuses, const std::string& field,
                       std::int64_t from_us, std::int64_t to_us);

}  // namespace handpick::camera_testing

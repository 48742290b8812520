// Helpers shared by the Dynamixel bus tests: a configuration for the seed's arm on a given
// device and chain.
#pragma once

#include <string>

#include "handpick/config/servo.pb.h"
#include "shared/config/config_loader.h"

namespace handpick::hardware::dynamixel::testing {

// The built-in servo_bus section pointed at `device`, with a margin generous enough for a
// loaded CI machine; `elbow_model` lets a test make the chain mixed (elbow on Protocol 2.0).
inline config::ServoBusConfig TestBusConfig(const std::string& device,
                                            const std::string& elbow_model = "mx28-p1") {
  config::ServoBusConfig bus = config::LoadRobotConfig(std::nullopt).servo_bus();
  bus.set_backend("dynamixel");
  bus.set_device(device);
  bus.set_reply_timeout_margin_us(100000);
  bus.set_max_consecutive_failures(3);
  bus.mutable_elbow()->set_model(elbow_model);
  return bus;
}

}  // namespace handpick::hardware::dynamixel::testing

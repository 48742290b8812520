// The wire's samples in Foxglove's well-known schemas.
#include "shared/telemetry/foxglove_convert.h"

#include <gtest/gtest.h>

#include <cstring>

#include "shared/dds/text_field.h"

namespace handpick::telemetry {
namespace {

// A sample with every byte zero, padding included.
template <class T>
T Zeroed() {
  T sample;
  std::memset(&sample, 0, sizeof(T));
  return sample;
}

TEST(FoxgloveConvert, FaultsBecomeFoxgloveLogLines) {
  auto fault = Zeroed<handpick_Fault>();
  dds::SetText(fault.robot_id, "arm1");
  fault.code = handpick_FAULT_SERVO_OVERLOAD;
  fault.severity = handpick_SEVERITY_CRITICAL;
  fault.active = true;
  fault.joint_index = 2;
  fault.time_us = 1'700'000'000'250'000;
  dds::SetText(fault.text, "reduce the load");
  foxglove::Log log;
  FaultLogInto(fault, &log);
  EXPECT_EQ(log.level(), foxglove::Log::FATAL);
  EXPECT_EQ(log.message(), "FAULT_SERVO_OVERLOAD raised (joint 2): reduce the load");
  EXPECT_EQ(log.name(), "robot_server/arm1");
  EXPECT_EQ(log.timestamp().seconds(), 1'700'000'000);
  EXPECT_EQ(log.timestamp().nanos(), 250'000'000);
  fault.active = false;
  fault.joint_index = -1;
  fault.text[0] = '\0';
  FaultLogInto(fault, &log);
  EXPECT_EQ(log.message(), "FAULT_SERVO_OVERLOAD cleared");
}

}  // namespace
}  // namespace handpick::telemetry

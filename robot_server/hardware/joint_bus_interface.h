// The joint servo bus behind one small interface (waist, shoulder, elbow, wrist pitch).
//
// Lifecycle: kUnconfigured --Open+Configure--> kConfigured --SetTorque(true)--> kTorqueOn.
// SetTorque(false) returns to kConfigured; Close() returns to kUnconfigured from anywhere.
// Goals are accepted only with torque on. Every call returns a status value and never
// throws; WriteGoals and ReadStates do not allocate, so they may run in the control loop.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace handpick::hardware {

enum class Joint : std::uint8_t { kWaist = 0, kShoulder = 1, kElbow = 2, kWristPitch = 3 };
inline constexpr std::size_t kJointCount = 4;

// Human-readable joint name ("waist", ...), for faults and logs.
constexpr std::string_view JointName(Joint joint) {
  constexpr std::array<std::string_view, kJointCount> names = {"waist", "shoulder", "elbow",
                                                              "wrist_pitch"};
  return names[static_cast<std::size_t>(joint)];
}

enum class BusState : std::uint8_t { kUnconfigured, kConfigured, kTorqueOn };

enum class BusStatus : std::uint8_t {
  kOk,
  kTimeout,         // a servo did not answer in time
  kCorrupt,         // checksum/CRC mismatch, bad length, wrong id in a reply
  kServoError,      // a reply carried error bits (overload, overheat, voltage, ...)
  kWrongState,      // the call is not allowed in the current lifecycle state
  kInvalidArgument, // NaN goal, goal outside the servo's range, unknown joint
  kIoError,         // the port failed (device unplugged, permission)
  kNotFound,        // ping/configure found no servo at a configured id
};

// Readable text for a status, e.g. "timeout".
std::string_view BusStatusName(BusStatus status);

// Servo error bits, the union of Protocol 1.0's and 2.0's hardware alarms.
enum ServoErrorBits : std::uint8_t {
  kErrorInputVoltage = 1 << 0,
  kErrorAngleLimit = 1 << 1,
  kErrorOverheating = 1 << 2,
  kErrorRange = 1 << 3,
  kErrorChecksum = 1 << 4,
  kErrorOverload = 1 << 5,
  kErrorInstruction = 1 << 6,
};

// What the bus knows of one joint after a read.
struct JointFeedback {
  double position_rad = 0;      // joint angle (zero offset and direction applied)
  double velocity_rad_s = 0;
  double load = 0;              // signed fraction of the servo's maximum torque, -1 … 1
  double temperature_c = 0;
  double voltage_v = 0;
  double goal_rad = 0;          // the last goal written
  std::uint8_t error_bits = 0;  // ServoErrorBits of the last reply
  BusStatus last_status = BusStatus::kOk;  // outcome of this joint's last read
  bool stale = false;           // the last read failed: values are the last good ones
  std::uint32_t consecutive_failures = 0;
  bool faulted = false;         // consecutive_failures reached the configured limit
  std::uint64_t timeouts = 0;   // counters since Open()
  std::uint64_t corrupt_replies = 0;
  std::uint64_t servo_errors = 0;
  // Replies that passed the checksum but implied a speed beyond the servo's limit: discarded
  // (counted in corrupt_replies too), the last good values kept.
  std::uint64_t implausible_readings = 0;
};

struct JointGoal {
  double position_rad = 0;
  double speed_rad_s = 0;  // 0 = the servo's maximum speed
};

using JointGoals = std::array<JointGoal, kJointCount>;
using JointFeedbacks = std::array<JointFeedback, kJointCount>;

class JointBusInterface {
 public:
  virtual ~JointBusInterface() = default;

  // Opens the transport and pings every configured servo, writes its settings
  // (return delay, limits) and leaves it torque-off: kUnconfigured → kConfigured.
  virtual BusStatus Configure() = 0;
  // Torque on (kConfigured → kTorqueOn) or off (kTorqueOn → kConfigured) for all joints.
  virtual BusStatus SetTorque(bool on) = 0;
  // Writes goal positions and speeds of all joints in one bus transaction.
  virtual BusStatus WriteGoals(const JointGoals& goals) = 0;
  // Reads the state of all joints; per-joint outcomes are in each JointFeedback.
  // Returns kOk when every joint answered, else the first failure's status.
  virtual BusStatus ReadStates(JointFeedbacks* feedback) = 0;
  // Torque off where possible and release the transport: → kUnconfigured.
  virtual void Close() = 0;

  virtual BusState state() const = 0;
  // After a failed Configure or SetTorque(true): what went wrong with each servo that did not
  // come up, e.g. "elbow (id 3): no reply after 9 tries (timeout)"; empty otherwise.
  virtual std::string_view bring_up_failures() const { return {}; }
  // Backend name for logs, e.g. "sim" or "dynamixel:/dev/ttyUSB0".
  virtual std::string_view name() const = 0;
};

}  // namespace handpick::hardware

// handpick-dxl's view of one serial bus: the command-line options, a link opened at one rate,
// finding a servo by id, and the error messages every command shares.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "robot_server/hardware/dynamixel/control_table.h"
#include "robot_server/hardware/dynamixel/serial_port.h"
#include "robot_server/hardware/dynamixel/servo_access.h"
#include "robot_server/hardware/dynamixel/transceiver.h"
#include "robot_server/hardware/joint_bus_interface.h"

namespace handpick::dxl_tool {

namespace dxl = hardware::dynamixel;

struct Options {
  std::string device;
  std::uint32_t baud = 0;
  std::string protocol = "auto";  // 1, 2, auto (commands) / both (scan)
  bool json_output = false;
  bool assume_yes = false;          // --yes: no confirmation questions
  std::uint32_t margin_us = 20000;  // generous: a set-up tool on a busy machine
  int id = 1;
  std::string item;
  std::string value;
  bool raw = false;
  std::string ids = "0-252";
  std::string bauds;
};

// A bus link at one baud rate, opened for the duration of one command. Throws
// std::runtime_error with one clear message when the device is missing or forbidden.
class Link {
 public:
  Link(const Options& options, std::uint32_t baud);
  dxl::Transceiver& get() { return link_; }
  std::uint32_t baud() const { return baud_; }

 private:
  dxl::SerialPort port_;
  dxl::Transceiver link_;
  std::uint32_t baud_;
};

// A servo that answered a ping: its protocol and model (nullptr when no table is known).
struct Found {
  dxl::Protocol protocol;
  const dxl::ServoModel* model;
  dxl::PingInfo info;
};

std::vector<dxl::Protocol> Protocols(const std::string& choice);
std::string ProtocolText(dxl::Protocol protocol);

// Pings `id` in every protocol of `protocols`, in up to `tries` rounds; nullopt when nothing
// answers. Several rounds by default: a loaded machine or a busy USB adapter now and then
// answers after the reply timeout, and both "none answers" and "that id is free" must mean it.
constexpr int kProbeTries = 3;
constexpr int kSurveyTries = 2;  // for sweeps over many ids (scan, setup's search)
std::optional<Found> Probe(Link& link, const std::vector<dxl::Protocol>& protocols, int id,
                           int tries = kProbeTries);
// The servo options.id, or std::runtime_error saying that nothing answers.
Found Identify(Link& link, const Options& options);
// `found`'s model, or std::runtime_error when this tool has no control table for it.
const dxl::ServoModel& RequireModel(const Found& found, int id);
// The item `name` of `model`, or std::invalid_argument listing the model's items.
const dxl::ControlItem& RequireItem(const dxl::ServoModel& model, const std::string& name);
// "waist", "shoulder", "elbow", "wrist_pitch".
std::string JointText(hardware::Joint joint);
[[noreturn]] void FailOn(hardware::BusStatus status, int id, const std::string& what);

// Writes `raw` to `item` of servo `id`; std::runtime_error when the servo refuses or is silent.
void WriteChecked(Link& link, const Found& found, int id, const dxl::ControlItem& item,
                  std::uint32_t raw);
// Reads `item` of servo `id`; std::runtime_error on failure.
std::uint32_t ReadChecked(Link& link, const Found& found, int id, const dxl::ControlItem& item);

}  // namespace handpick::dxl_tool

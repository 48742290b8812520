// handpick-dxl: set-up tool for the arm's Dynamixel servos — find them (scan), identify them
// (ping, info), read and write control-table items by name in SI units, change id and baud
// rate, switch torque off, reboot. Talks to a real bus or to handpick-virtual-bus.
#include <CLI/CLI.hpp>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "handpick/config/robot.pb.h"
#include "robot_server/hardware/dynamixel/control_table.h"
#include "robot_server/hardware/dynamixel/instructions.h"
#include "robot_server/hardware/dynamixel/serial_port.h"
#include "robot_server/hardware/dynamixel/servo_access.h"
#include "shared/app/program.h"
#include "shared/config/config_loader.h"

namespace dxl = handpick::hardware::dynamixel;
using handpick::hardware::BusStatus;
using handpick::hardware::BusStatusName;
using nlohmann::json;

namespace {

struct Options {
  std::string device;
  std::uint32_t baud = 0;
  std::string protocol = "auto";  // 1, 2, auto (commands) / both (scan)
  bool json_output = false;
  std::uint32_t margin_us = 20000;  // generous: a set-up tool on a busy machine
  int id = 1;
  std::string item;
  std::string value;
  bool raw = false;
  std::string ids = "0-252";
  std::string bauds;
};

// A bus link at one baud rate, opened for the duration of one command.
class Link {
 public:
  Link(const Options& options, std::uint32_t baud)
      : port_(dxl::SerialOptions{options.device, baud, true, true, 1, "/sys"}),
        link_(&port_, dxl::LinkTiming{0, options.margin_us, false}) {
    if (port_.Open() != dxl::IoStatus::kOk)
      throw std::runtime_error(std::string(port_.last_error()));
  }
  dxl::Transceiver& get() { return link_; }

 private:
  dxl::SerialPort port_;
  dxl::Transceiver link_;
};

std::vector<dxl::Protocol> Protocols(const std::string& choice) {
  if (choice == "1") return {dxl::Protocol::kV1};
  if (choice == "2") return {dxl::Protocol::kV2};
  if (choice == "auto" || choice == "both") return {dxl::Protocol::kV1, dxl::Protocol::kV2};
  throw std::invalid_argument("use 1, 2 or auto");
}

std::string ProtocolText(dxl::Protocol p) { return p == dxl::Protocol::kV1 ? "1.0" : "2.0"; }

void Emit(const Options& options, const json& result, const std::string& text) {
  if (options.json_output)
    std::cout << result.dump() << "\n";
  else
    std::cout << text << "\n";
}

[[noreturn]] void FailOn(BusStatus status, int id, const std::string& what) {
  throw std::runtime_error(what + " of id " + std::to_string(id) +
                           " failed: " + std::string(BusStatusName(status)) +
                           " (check --device, --baud, --protocol and the servo's power)");
}

// The servo `id`: its protocol and model, found by ping (every protocol allowed by --protocol).
struct Found {
  dxl::Protocol protocol;
  const dxl::ServoModel* model;
  dxl::PingInfo info;
};

Found Identify(Link& link, const Options& options) {
  for (dxl::Protocol protocol : Protocols(options.protocol)) {
    dxl::PingInfo info;
    const BusStatus status =
        dxl::PingServo(link.get(), protocol, static_cast<std::uint8_t>(options.id), &info);
    if (status == BusStatus::kOk || status == BusStatus::kServoError) {
      return {protocol, dxl::FindModelByNumber(protocol, info.model_number), info};
    }
  }
  throw std::runtime_error("no servo answers at id " + std::to_string(options.id) + " on " +
                           options.device + " at " + std::to_string(options.baud) +
                           " bit/s; try `handpick-dxl scan`");
}

const dxl::ServoModel& RequireModel(const Found& found, int id) {
  if (found.model == nullptr) {
    throw std::runtime_error("id " + std::to_string(id) + " is model number " +
                             std::to_string(found.info.model_number) +
                             ", which this tool has no control table for");
  }
  return *found.model;
}

const dxl::ControlItem& RequireItem(const dxl::ServoModel& model, const std::string& name) {
  const dxl::ControlItem* item = model.FindByName(name);
  if (item != nullptr) return *item;
  std::string names;
  for (const dxl::ControlItem& entry : model.items) names += " " + std::string(entry.name);
  throw std::invalid_argument("\"" + name + "\" is not an item of " + std::string(model.display) +
                              "; items:" + names);
}

std::pair<std::uint32_t, std::uint32_t> ParseRange(const std::string& text) {
  const std::size_t dash = text.find('-');
  const auto first = static_cast<std::uint32_t>(std::stoul(text.substr(0, dash)));
  const auto last = dash == std::string::npos
                        ? first
                        : static_cast<std::uint32_t>(std::stoul(text.substr(dash + 1)));
  if (first > last || last > 252) throw std::invalid_argument("use A-B within 0-252");
  return {first, last};
}

std::vector<std::uint32_t> ScanBauds(const Options& options, dxl::Protocol protocol) {
  if (options.bauds.empty()) return {options.baud};
  if (options.bauds == "all") {
    const auto rates = dxl::StandardBaudRates(protocol);
    return {rates.begin(), rates.end()};
  }
  std::vector<std::uint32_t> rates;
  std::stringstream in(options.bauds);
  for (std::string rate; std::getline(in, rate, ',');) rates.push_back(std::stoul(rate));
  return rates;
}

int Scan(const Options& options) {
  const auto [first, last] = ParseRange(options.ids);
  json found = json::array();
  std::string text;
  for (dxl::Protocol protocol : Protocols(options.protocol)) {
    for (std::uint32_t baud : ScanBauds(options, protocol)) {
      std::cerr << "scanning " << options.device << " at " << baud << " bit/s, Protocol "
                << ProtocolText(protocol) << ", ids " << first << "-" << last << "\n";
      Link link(options, baud);
      for (std::uint32_t id = first; id <= last; ++id) {
        dxl::PingInfo info;
        const BusStatus status =
            dxl::PingServo(link.get(), protocol, static_cast<std::uint8_t>(id), &info);
        if (status != BusStatus::kOk && status != BusStatus::kServoError) continue;
        const dxl::ServoModel* model = dxl::FindModelByNumber(protocol, info.model_number);
        const std::string name = model ? std::string(model->name) : "unknown";
        found.push_back({{"id", id},
                         {"protocol", ProtocolText(protocol)},
                         {"baud", baud},
                         {"model_number", info.model_number},
                         {"model", name},
                         {"firmware", info.firmware}});
        text += "id " + std::to_string(id) + "  protocol " + ProtocolText(protocol) + "  " +
                std::to_string(baud) + " bit/s  model " + std::to_string(info.model_number) + " (" +
                name + ")  firmware " + std::to_string(info.firmware) + "\n";
      }
    }
  }
  std::cerr << found.size() << " servo(s) found\n";
  Emit(options, found, text.empty() ? "no servo found" : text.substr(0, text.size() - 1));
  return found.empty() ? handpick::app::kExitFailure : handpick::app::kExitOk;
}

json ItemJson(const dxl::ServoModel& model, const dxl::ControlItem& item, std::uint32_t raw) {
  return {{"item", item.name},
          {"raw", raw},
          {"value", dxl::RawToUnits(model, item, raw)},
          {"unit", dxl::UnitName(item.unit)}};
}

int Info(const Options& options) {
  Link link(options, options.baud);
  const Found found = Identify(link, options);
  json result = {{"id", options.id},
                 {"protocol", ProtocolText(found.protocol)},
                 {"model_number", found.info.model_number},
                 {"firmware", found.info.firmware},
                 {"model", found.model ? std::string(found.model->name) : "unknown"}};
  std::string text = "id " + std::to_string(options.id) + "  protocol " +
                     ProtocolText(found.protocol) + "  model " +
                     result["model"].get<std::string>() + " (" +
                     std::to_string(found.info.model_number) + ")  firmware " +
                     std::to_string(found.info.firmware);
  if (found.model != nullptr) {
    for (dxl::Item which :
         {dxl::Item::kBaudRate, dxl::Item::kReturnDelayTime, dxl::Item::kPresentPosition,
          dxl::Item::kPresentTemperature, dxl::Item::kPresentVoltage}) {
      const dxl::ControlItem& item = found.model->Get(which);
      std::uint32_t raw = 0;
      if (dxl::ReadItem(link.get(), found.protocol, static_cast<std::uint8_t>(options.id), item,
                        &raw) != BusStatus::kOk) {
        continue;
      }
      result[std::string(item.name)] = dxl::RawToUnits(*found.model, item, raw);
      text += "\n  " + std::string(item.name) + " = " +
              std::to_string(dxl::RawToUnits(*found.model, item, raw)) + " " +
              std::string(dxl::UnitName(item.unit));
    }
  }
  Emit(options, result, text);
  return handpick::app::kExitOk;
}

int Ping(const Options& options) {
  Link link(options, options.baud);
  const Found found = Identify(link, options);
  Emit(options,
       {{"id", options.id},
        {"protocol", ProtocolText(found.protocol)},
        {"model_number", found.info.model_number}},
       "id " + std::to_string(options.id) + " answers (Protocol " + ProtocolText(found.protocol) +
           ", model number " + std::to_string(found.info.model_number) + ")");
  return handpick::app::kExitOk;
}

int Read(const Options& options) {
  Link link(options, options.baud);
  const Found found = Identify(link, options);
  const dxl::ServoModel& model = RequireModel(found, options.id);
  const dxl::ControlItem& item = RequireItem(model, options.item);
  std::uint32_t raw = 0;
  const BusStatus status =
      dxl::ReadItem(link.get(), found.protocol, static_cast<std::uint8_t>(options.id), item, &raw);
  if (status != BusStatus::kOk && status != BusStatus::kServoError)
    FailOn(status, options.id, "read");
  const double value = dxl::RawToUnits(model, item, raw);
  Emit(options, ItemJson(model, item, raw),
       options.raw ? std::to_string(raw)
                   : std::to_string(value) + " " + std::string(dxl::UnitName(item.unit)) +
                         " (raw " + std::to_string(raw) + ")");
  return handpick::app::kExitOk;
}

std::uint32_t ParseValue(const dxl::ServoModel& model, const dxl::ControlItem& item,
                         const std::string& text, bool raw) {
  const double number = std::stod(text);
  if (raw) return static_cast<std::uint32_t>(number);
  const std::optional<std::uint32_t> value = dxl::UnitsToRaw(model, item, number);
  if (!value) {
    throw std::invalid_argument(text + " " + std::string(dxl::UnitName(item.unit)) +
                                " cannot be stored in " + std::string(item.name));
  }
  return *value;
}

int WriteRaw(const Options& options, const std::string& item_name, std::uint32_t* raw_out,
             const std::optional<std::uint32_t>& raw_value) {
  Link link(options, options.baud);
  const Found found = Identify(link, options);
  const dxl::ServoModel& model = RequireModel(found, options.id);
  const dxl::ControlItem& item = RequireItem(model, item_name);
  if (item.access != dxl::Access::kReadWrite) {
    throw std::invalid_argument(std::string(item.name) + " is read-only");
  }
  const std::uint32_t raw =
      raw_value ? *raw_value : ParseValue(model, item, options.value, options.raw);
  const BusStatus status =
      dxl::WriteItem(link.get(), found.protocol, static_cast<std::uint8_t>(options.id), item, raw);
  if (status != BusStatus::kOk) FailOn(status, options.id, "write of " + item_name);
  *raw_out = raw;
  return handpick::app::kExitOk;
}

int Write(const Options& options) {
  std::uint32_t raw = 0;
  WriteRaw(options, options.item, &raw, std::nullopt);
  Emit(options, {{"id", options.id}, {"item", options.item}, {"raw", raw}},
       "wrote " + options.item + " = raw " + std::to_string(raw) + " to id " +
           std::to_string(options.id));
  return handpick::app::kExitOk;
}

// The acknowledgement of an id change may carry either id: success is the new id answering.
int SetId(const Options& options) {
  std::uint32_t raw = 0;
  const int new_id = std::stoi(options.value);
  try {
    WriteRaw(options, "id", &raw, static_cast<std::uint32_t>(new_id));
  } catch (const std::runtime_error&) {
  }
  Options moved = options;
  moved.id = new_id;
  Link link(moved, moved.baud);
  const Found found = Identify(link, moved);
  Emit(options,
       {{"id", new_id}, {"previous_id", options.id}, {"protocol", ProtocolText(found.protocol)}},
       "id " + std::to_string(options.id) + " is now id " + std::to_string(new_id));
  return handpick::app::kExitOk;
}

int Reboot(const Options& options) {
  Link link(options, options.baud);
  const Found found = Identify(link, options);
  dxl::ReplySlot slot;
  slot.id = static_cast<std::uint8_t>(options.id);
  const BusStatus status = link.get().Transact(dxl::MakeReboot(found.protocol, slot.id), &slot);
  if (status != BusStatus::kOk) FailOn(status, options.id, "reboot");
  Emit(options, {{"id", options.id}, {"rebooted", true}},
       "rebooted id " + std::to_string(options.id));
  return handpick::app::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Set-up tool for Dynamixel servos (AX-12A, MX-28 on Protocol 1.0 and 2.0).\n"
      "Device and baud default to servo_bus.device/baud of the robot configuration.",
      "handpick-dxl"};
  handpick::app::CommonFlags common;
  handpick::app::AddCommonFlags(app, common);
  Options options;
  app.add_option("--device", options.device, "Serial device (default: servo_bus.device)");
  app.add_option("--baud", options.baud, "Baud rate, bit/s (default: servo_bus.baud)");
  app.add_option("--protocol", options.protocol, "1, 2, or auto (try both)")->capture_default_str();
  app.add_flag("--json", options.json_output, "Print results as JSON");
  app.add_option("--margin-us", options.margin_us, "Reply timeout margin, microseconds")
      ->capture_default_str();
  app.require_subcommand(1);
  auto* scan = app.add_subcommand("scan", "Find servos: every id of --ids at --bauds");
  scan->add_option("--ids", options.ids, "Id range A-B")->capture_default_str();
  scan->add_option("--bauds", options.bauds, "Comma-separated rates, or \"all\" standard rates");
  const auto with_id = [&](const char* name, const char* help) {
    auto* command = app.add_subcommand(name, help);
    command->add_option("ID", options.id, "Servo id")->required()->check(CLI::Range(0, 252));
    return command;
  };
  with_id("ping", "Check that a servo answers");
  with_id("info", "Model, firmware, baud rate and present state of a servo");
  auto* read = with_id("read", "Read a control-table item (SI units; --raw for raw)");
  read->add_option("ITEM", options.item, "Item name, e.g. present_position")->required();
  read->add_flag("--raw", options.raw, "Print the raw value");
  auto* write = with_id("write", "Write a control-table item (SI units; --raw for raw)");
  write->add_option("ITEM", options.item, "Item name, e.g. goal_position")->required();
  write->add_option("VALUE", options.value, "Value in the item's unit")->required();
  write->add_flag("--raw", options.raw, "VALUE is raw");
  auto* set_id = with_id("set-id", "Give a servo a new id");
  set_id->add_option("NEW_ID", options.value, "New id")->required()->check(CLI::Range(0, 252));
  auto* set_baud = with_id("set-baud", "Set a servo's baud rate (bit/s)");
  set_baud->add_option("BPS", options.value, "New rate, bit/s")->required();
  with_id("torque-off", "Switch a servo's torque off");
  with_id("reboot", "Reboot a servo");

  return handpick::app::RunProgram(app, argc, argv, common, [&]() -> int {
    const auto config = handpick::config::LoadRobotConfig(common.config_path());
    if (common.print_config) return handpick::app::PrintConfig(config);
    if (options.device.empty()) options.device = config.servo_bus().device();
    if (options.baud == 0) options.baud = config.servo_bus().baud();
    const std::string command = app.get_subcommands().front()->get_name();
    if (command == "scan") return Scan(options);
    if (command == "ping") return Ping(options);
    if (command == "info") return Info(options);
    if (command == "read") return Read(options);
    if (command == "write") return Write(options);
    if (command == "reboot") return Reboot(options);
    std::uint32_t raw = 0;
    if (command == "set-id") return SetId(options);
    if (command == "set-baud") {
      options.raw = false;
      WriteRaw(options, "baud_rate", &raw, std::nullopt);
    }
    if (command == "torque-off") WriteRaw(options, "torque_enable", &raw, 0u);
    Emit(options, {{"id", options.id}, {"command", command}, {"raw", raw}, {"ok", true}},
         command + " done for id " + std::to_string(options.id));
    return handpick::app::kExitOk;
  });
}

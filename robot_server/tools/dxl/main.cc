// handpick-dxl: set-up tool for the arm's Dynamixel servos — find them (scan), identify them
// (ping, info), read and write control-table items by name in SI units, change id and baud
// rate, switch torque off, reboot, assign ids and rates one servo at a time (setup) and
// calibrate the joints (calibrate). Talks to a real bus or to handpick-virtual-bus. Every
// write is range-checked against the model's control table, and every change the servo keeps
// after power-off is confirmed unless --yes.
#include <CLI/CLI.hpp>
#include <iostream>
#include <stdexcept>
#include <string>

#include "robot_server/hardware/hardware_config_validation.h"
#include "robot_server/tools/dxl/calibrate_command.h"
#include "robot_server/tools/dxl/commands.h"
#include "robot_server/tools/dxl/setup_command.h"
#include "shared/app/program.h"

namespace dxl_tool = handpick::dxl_tool;

namespace {

CLI::App* WithId(CLI::App& app, dxl_tool::Options& options, const char* name, const char* help) {
  auto* command = app.add_subcommand(name, help);
  command->add_option("ID", options.id, "Servo id")->required()->check(CLI::Range(0, 252));
  return command;
}

void AddServoCommands(CLI::App& app, dxl_tool::Options& options) {
  auto* scan = app.add_subcommand("scan", "Find servos: every id of --ids at --bauds");
  scan->add_option("--ids", options.ids, "Id range A-B")->capture_default_str();
  scan->add_option("--bauds", options.bauds, "Comma-separated rates, or \"all\" standard rates");
  WithId(app, options, "ping", "Check that a servo answers");
  WithId(app, options, "info", "Model, firmware, baud rate and present state of a servo");
  auto* read = WithId(app, options, "read", "Read a control-table item (SI units; --raw for raw)");
  read->add_option("ITEM", options.item, "Item name, e.g. present_position")->required();
  read->add_flag("--raw", options.raw, "Print the raw value");
  auto* write = WithId(app, options, "write",
                       "Write a control-table item (SI units; --raw for raw), refused outside the "
                       "model's range; EEPROM items are confirmed; id and baud_rate are checked "
                       "like set-id and set-baud");
  write->add_option("ITEM", options.item, "Item name, e.g. goal_position")->required();
  write->add_option("VALUE", options.value, "Value in the item's unit")->required();
  write->add_flag("--raw", options.raw, "VALUE is raw");
  auto* set_id = WithId(app, options, "set-id",
                        "Give a servo a new id (refused when a servo already answers at it)");
  set_id->add_option("NEW_ID", options.value, "New id, 0-252")->required();
  auto* set_baud = WithId(app, options, "set-baud",
                          "Set a servo's baud rate (refused when the model cannot use it or a "
                          "servo with the same id already answers at it)");
  set_baud->add_option("BPS", options.value, "New rate, bit/s (a raw code with --raw)")->required();
  set_baud->add_flag("--raw", options.raw, "BPS is the raw baud code");
  WithId(app, options, "torque-off", "Switch a servo's torque off");
  WithId(app, options, "reboot", "Reboot a servo");
}

int RunCommand(const std::string& command, const handpick::config::RobotConfig& config,
               dxl_tool::Options& options, dxl_tool::GuidedOptions& guided) {
  dxl_tool::Prompter prompter(std::cin, std::cerr, options.assume_yes);
  if (command == "scan") return dxl_tool::Scan(options);
  if (command == "ping") return dxl_tool::Ping(options);
  if (command == "info") return dxl_tool::Info(options);
  if (command == "read") return dxl_tool::Read(options);
  if (command == "write") return dxl_tool::Write(options, prompter);
  if (command == "set-id") return dxl_tool::SetId(options, prompter);
  if (command == "set-baud") return dxl_tool::SetBaud(options, prompter);
  if (command == "torque-off") return dxl_tool::TorqueOff(options);
  if (command == "reboot") return dxl_tool::Reboot(options);
  if (command == "setup") return dxl_tool::Setup(options, guided, config, prompter);
  return dxl_tool::Calibrate(options, guided, config, prompter);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Set-up tool for Dynamixel servos (AX-12A, MX-28 on Protocol 1.0 and 2.0).\n"
      "Device and baud default to servo_bus.device/baud of the robot configuration.\n"
      "Writes are checked against the model's control table; changes a servo keeps after\n"
      "power-off (id, baud rate, limits, other EEPROM items) ask for confirmation unless --yes.",
      "handpick-dxl"};
  handpick::app::CommonFlags common;
  handpick::app::AddCommonFlags(app, common);
  dxl_tool::Options options;
  dxl_tool::GuidedOptions guided;
  app.add_option("--device", options.device, "Serial device (default: servo_bus.device)");
  app.add_option("--baud", options.baud, "Baud rate, bit/s (default: servo_bus.baud)");
  app.add_option("--protocol", options.protocol, "1, 2, or auto (try both)")->capture_default_str();
  app.add_flag("--json", options.json_output, "Print results as JSON");
  app.add_flag("--yes,-y", options.assume_yes,
               "Answer yes to every confirmation (the guided steps still wait for Enter)");
  app.add_option("--margin-us", options.margin_us, "Reply timeout margin, microseconds")
      ->capture_default_str();
  app.require_subcommand(0, 1);  // none with --print-config alone
  app.fallthrough();             // --yes, --json, --device … also after the command
  AddServoCommands(app, options);
  dxl_tool::AddSetupCommand(app, guided);
  dxl_tool::AddCalibrateCommand(app, guided);

  return handpick::app::RunProgram(app, argc, argv, common, [&]() -> int {
    const auto config = handpick::hardware::LoadCheckedRobotConfig(common.config_path());
    if (common.print_config) return handpick::app::PrintConfig(config);
    if (app.get_subcommands().empty()) {
      throw std::invalid_argument(
          "a command is required (scan, ping, info, read, write, set-id, "
          "set-baud, torque-off, reboot, setup, calibrate); see --help");
    }
    if (options.device.empty()) options.device = config.servo_bus().device();
    if (options.baud == 0) options.baud = config.servo_bus().baud();
    return RunCommand(app.get_subcommands().front()->get_name(), config, options, guided);
  });
}

// handpick-dxl's commands, one function each: the exit code, output on stdout (text or JSON),
// progress and questions on stderr.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "robot_server/tools/dxl/dxl_bus.h"
#include "robot_server/tools/dxl/prompt.h"

namespace handpick::dxl_tool {

int Scan(const Options& options);
int Ping(const Options& options);
int Info(const Options& options);
int Read(const Options& options);
// Writes options.value to options.item after the range check; id and baud_rate go through
// ChangeId / ChangeBaud, EEPROM items are confirmed.
int Write(const Options& options, Prompter& prompter);
int SetId(const Options& options, Prompter& prompter);
int SetBaud(const Options& options, Prompter& prompter);
int TorqueOff(const Options& options);
int Reboot(const Options& options);

// Prints `result` as JSON with --json, else `text`.
void Emit(const Options& options, const nlohmann::json& result, const std::string& text);

}  // namespace handpick::dxl_tool

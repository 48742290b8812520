#include "robot_server/tools/dxl/commands.h"

#include <iostream>
#include <sstream>
#include <stdexcept>

#include "robot_server/hardware/dynamixel/instructions.h"
#include "robot_server/tools/dxl/servo_changes.h"
#include "robot_server/tools/dxl/write_check.h"
#include "shared/app/program.h"

namespace handpick::dxl_tool {

using hardware::BusStatus;
using nlohmann::json;

namespace {

std::pair<std::uint32_t, std::uint32_t> ParseRange(const std::string& text) {
  const std::size_t dash = text.find('-');
  const auto first = static_cast<std::uint32_t>(std::stoul(text.substr(0, dash)));
  const auto last = dash == std::string::npos
                        ? first
                        : static_cast<std::uint32_t>(std::stoul(text.substr(dash + 1)));
  if (first > last || last > 252) throw std::invalid_argument("--ids: use A-B within 0-252");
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

json ItemJson(const dxl::ServoModel& model, const dxl::ControlItem& item, std::uint32_t raw) {
  return {{"item", item.name},
          {"raw", raw},
          {"value", dxl::RawToUnits(model, item, raw)},
          {"unit", dxl::UnitName(item.unit)}};
}

std::string ModelName(const Found& found) {
  return found.model ? std::string(found.model->name) : "unknown";
}

std::optional<std::uint64_t> WholeNumber(const std::string& text) {
  std::uint64_t value = 0;
  std::istringstream in(text);
  if (!(in >> value) || !in.eof() || text.find('-') != std::string::npos) return std::nullopt;
  return value;
}

// The rate that `text` (bit/s, or a raw baud code with --raw) names for servo options.id.
std::uint32_t RequestedRate(const Options& options, const std::string& text) {
  if (!options.raw) {
    const auto bps = WholeNumber(text);
    if (!bps || *bps > 100000000) {
      throw std::invalid_argument("\"" + text +
                                  "\" is not a baud rate in bit/s; nothing was "
                                  "written");
    }
    return static_cast<std::uint32_t>(*bps);
  }
  Link link(options, options.baud);
  const Found found = Identify(link, options);
  const dxl::ServoModel& model = RequireModel(found, options.id);
  const CheckedValue code = CheckWriteValue(model, model.Get(dxl::Item::kBaudRate), text, true);
  if (!code.raw) throw std::invalid_argument(code.refusal);
  return *dxl::BaudCodeToBps(found.protocol, *code.raw);
}

}  // namespace

void Emit(const Options& options, const json& result, const std::string& text) {
  std::cout << (options.json_output ? result.dump() : text) << "\n";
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
        // Two rounds per id, not three: a survey of 253 ids stays a few seconds per rate,
        // and one late reply still does not hide a servo (seen on a loaded machine).
        const auto servo = Probe(link, {protocol}, static_cast<int>(id), kSurveyTries);
        if (!servo) continue;
        found.push_back({{"id", id},
                         {"protocol", ProtocolText(protocol)},
                         {"baud", baud},
                         {"model_number", servo->info.model_number},
                         {"model", ModelName(*servo)},
                         {"firmware", servo->info.firmware}});
        text += "id " + std::to_string(id) + "  protocol " + ProtocolText(protocol) + "  " +
                std::to_string(baud) + " bit/s  model " + std::to_string(servo->info.model_number) +
                " (" + ModelName(*servo) + ")  firmware " + std::to_string(servo->info.firmware) +
                "\n";
      }
    }
  }
  std::cerr << found.size() << " servo(s) found\n";
  Emit(options, found, text.empty() ? "no servo found" : text.substr(0, text.size() - 1));
  return found.empty() ? app::kExitFailure : app::kExitOk;
}

int Info(const Options& options) {
  Link link(options, options.baud);
  const Found found = Identify(link, options);
  json result = {{"id", options.id},
                 {"protocol", ProtocolText(found.protocol)},
                 {"model_number", found.info.model_number},
                 {"firmware", found.info.firmware},
                 {"model", ModelName(found)}};
  std::string text = "id " + std::to_string(options.id) + "  protocol " +
                     ProtocolText(found.protocol) + "  model " + ModelName(found) + " (" +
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
      const double value = dxl::RawToUnits(*found.model, item, raw);
      result[std::string(item.name)] = value;
      text += "\n  " + std::string(item.name) + " = " + std::to_string(value) + " " +
              std::string(dxl::UnitName(item.unit));
    }
  }
  Emit(options, result, text);
  return app::kExitOk;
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
  return app::kExitOk;
}

int Read(const Options& options) {
  Link link(options, options.baud);
  const Found found = Identify(link, options);
  const dxl::ServoModel& model = RequireModel(found, options.id);
  const dxl::ControlItem& item = RequireItem(model, options.item);
  const std::uint32_t raw = ReadChecked(link, found, options.id, item);
  const double value = dxl::RawToUnits(model, item, raw);
  Emit(options, ItemJson(model, item, raw),
       options.raw ? std::to_string(raw)
                   : std::to_string(value) + " " + std::string(dxl::UnitName(item.unit)) +
                         " (raw " + std::to_string(raw) + ")");
  return app::kExitOk;
}

int Write(const Options& options, Prompter& prompter) {
  dxl::Item which{};
  {
    Link link(options, options.baud);
    which = RequireItem(RequireModel(Identify(link, options), options.id), options.item).item;
  }
  // The id and the rate decide whether the servo can be reached: never written unchecked.
  if (which == dxl::Item::kId) return SetId(options, prompter);
  if (which == dxl::Item::kBaudRate) return SetBaud(options, prompter);
  Link link(options, options.baud);
  const Found found = Identify(link, options);
  const dxl::ServoModel& model = RequireModel(found, options.id);
  const dxl::ControlItem& item = RequireItem(model, options.item);
  const CheckedValue value = CheckWriteValue(model, item, options.value, options.raw);
  if (!value.raw) throw std::invalid_argument(value.refusal);
  if (dxl::IsPersistent(model, item) &&
      !prompter.Confirm("Write " + options.item + " = raw " + std::to_string(*value.raw) +
                        " to id " + std::to_string(options.id) +
                        "? It is kept in the servo's EEPROM after power-off.")) {
    throw std::runtime_error("write of " + options.item + " not confirmed; nothing was written");
  }
  WriteChecked(link, found, options.id, item, *value.raw);
  Emit(options, {{"id", options.id}, {"item", options.item}, {"raw", *value.raw}},
       "wrote " + options.item + " = raw " + std::to_string(*value.raw) + " to id " +
           std::to_string(options.id));
  return app::kExitOk;
}

int SetId(const Options& options, Prompter& prompter) {
  const auto new_id = WholeNumber(options.value);
  if (!new_id || *new_id > 252) {
    throw std::invalid_argument("new id \"" + options.value +
                                "\" is not an id 0 … 252 (253 is reserved, 254 the broadcast "
                                "id); nothing was written");
  }
  const Found found = ChangeId(options, static_cast<int>(*new_id), prompter);
  Emit(options,
       {{"id", *new_id}, {"previous_id", options.id}, {"protocol", ProtocolText(found.protocol)}},
       "id " + std::to_string(options.id) + " is now id " + std::to_string(*new_id));
  return app::kExitOk;
}

int SetBaud(const Options& options, Prompter& prompter) {
  const std::uint32_t bps = RequestedRate(options, options.value);
  ChangeBaud(options, bps, prompter);
  Emit(options, {{"id", options.id}, {"baud", bps}, {"previous_baud", options.baud}},
       "id " + std::to_string(options.id) + " now runs at " + std::to_string(bps) +
           " bit/s (use --baud " + std::to_string(bps) + ")");
  return app::kExitOk;
}

int TorqueOff(const Options& options) {
  Link link(options, options.baud);
  const Found found = Identify(link, options);
  WriteChecked(link, found, options.id,
               RequireModel(found, options.id).Get(dxl::Item::kTorqueEnable), 0);
  Emit(options, {{"id", options.id}, {"command", "torque-off"}, {"ok", true}},
       "torque off for id " + std::to_string(options.id));
  return app::kExitOk;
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
  return app::kExitOk;
}

}  // namespace handpick::dxl_tool

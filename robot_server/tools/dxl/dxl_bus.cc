#include "robot_server/tools/dxl/dxl_bus.h"

#include <stdexcept>

#include "robot_server/hardware/dynamixel/serial_device_check.h"

namespace handpick::dxl_tool {

using hardware::BusStatus;

namespace {

dxl::SerialPort OpenedPort(const Options& options, std::uint32_t baud) {
  if (const auto problem = dxl::SerialDeviceProblem(options.device)) {
    throw std::runtime_error(*problem);
  }
  return dxl::SerialPort(dxl::SerialOptions{options.device, baud, true, true, 1, "/sys"});
}

}  // namespace

Link::Link(const Options& options, std::uint32_t baud)
    : port_(OpenedPort(options, baud)),
      link_(&port_, dxl::LinkTiming{0, options.margin_us, false}),
      baud_(baud) {
  if (port_.Open() != dxl::IoStatus::kOk) throw std::runtime_error(std::string(port_.last_error()));
}

std::vector<dxl::Protocol> Protocols(const std::string& choice) {
  if (choice == "1") return {dxl::Protocol::kV1};
  if (choice == "2") return {dxl::Protocol::kV2};
  if (choice == "auto" || choice == "both") return {dxl::Protocol::kV1, dxl::Protocol::kV2};
  throw std::invalid_argument("--protocol " + choice + ": use 1, 2 or auto");
}

std::string ProtocolText(dxl::Protocol protocol) {
  return protocol == dxl::Protocol::kV1 ? "1.0" : "2.0";
}

std::optional<Found> Probe(Link& link, const std::vector<dxl::Protocol>& protocols, int id,
                           int tries) {
  for (int attempt = 0; attempt < tries; ++attempt) {
    for (dxl::Protocol protocol : protocols) {
      dxl::PingInfo info;
      const BusStatus status =
          dxl::PingServo(link.get(), protocol, static_cast<std::uint8_t>(id), &info);
      if (status == BusStatus::kOk || status == BusStatus::kServoError) {
        return Found{protocol, dxl::FindModelByNumber(protocol, info.model_number), info};
      }
    }
  }
  return std::nullopt;
}

Found Identify(Link& link, const Options& options) {
  if (auto found = Probe(link, Protocols(options.protocol), options.id)) return *found;
  throw std::runtime_error("no servo answers at id " + std::to_string(options.id) + " on " +
                           options.device + " at " + std::to_string(link.baud()) +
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

std::string JointText(hardware::Joint joint) { return std::string(hardware::JointName(joint)); }

void FailOn(BusStatus status, int id, const std::string& what) {
  throw std::runtime_error(what + " of id " + std::to_string(id) +
                           " failed: " + std::string(hardware::BusStatusName(status)) +
                           " (check --device, --baud, --protocol and the servo's power)");
}

void WriteChecked(Link& link, const Found& found, int id, const dxl::ControlItem& item,
                  std::uint32_t raw) {
  const BusStatus status =
      dxl::WriteItem(link.get(), found.protocol, static_cast<std::uint8_t>(id), item, raw);
  if (status != BusStatus::kOk) FailOn(status, id, "write of " + std::string(item.name));
}

std::uint32_t ReadChecked(Link& link, const Found& found, int id, const dxl::ControlItem& item) {
  std::uint32_t raw = 0;
  const BusStatus status =
      dxl::ReadItem(link.get(), found.protocol, static_cast<std::uint8_t>(id), item, &raw);
  if (status != BusStatus::kOk && status != BusStatus::kServoError) {
    FailOn(status, id, "read of " + std::string(item.name));
  }
  return raw;
}

}  // namespace handpick::dxl_tool

#include "robot_server/tools/dxl/write_check.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

namespace handpick::dxl_tool {
namespace {

std::string Number(double value) {
  std::ostringstream out;
  out.precision(4);
  out << value;
  return out.str();
}

std::string Unit(const dxl::ControlItem& item) {
  const std::string_view unit = dxl::UnitName(item.unit);
  return unit.empty() ? "" : " " + std::string(unit);
}

CheckedValue Refuse(const dxl::ServoModel& model, const dxl::ControlItem& item,
                    const std::string& what) {
  return {std::nullopt, std::string(item.name) + ": " + what + "; " + std::string(model.display) +
                            " accepts " + DescribeRange(model, item) + "; nothing was written"};
}

CheckedValue CheckRaw(const dxl::ServoModel& model, const dxl::ControlItem& item,
                      const std::string& text) {
  std::uint64_t value = 0;
  const auto parsed = std::from_chars(text.data(), text.data() + text.size(), value);
  if (parsed.ec != std::errc() || parsed.ptr != text.data() + text.size()) {
    return Refuse(model, item, "raw value \"" + text + "\" is not a whole number ≥ 0");
  }
  const dxl::RawRange range = dxl::AcceptedRange(model, item);
  if (value < range.min || value > range.max) {
    return Refuse(model, item, "raw " + text + " is out of range");
  }
  return {static_cast<std::uint32_t>(value), ""};
}

// Only the standard rates: a servo at another one is lost to `scan --bauds all`.
CheckedValue CheckBaud(const dxl::ServoModel& model, const dxl::ControlItem& item, double bps) {
  const auto rates = dxl::StandardBaudRates(model.protocol);
  const bool standard = std::find(rates.begin(), rates.end(), bps) != rates.end();
  const auto code =
      standard ? dxl::BpsToBaudCode(model.protocol, static_cast<std::uint32_t>(bps)) : std::nullopt;
  if (!code) {
    return {std::nullopt, std::string(item.name) + ": " + std::to_string(std::llround(bps)) +
                              " bit/s is not a standard rate of " + std::string(model.display) +
                              " (a servo at another rate is lost to scan --bauds all); use one "
                              "of " +
                              DescribeRates(model.protocol) + "; nothing was written"};
  }
  return {*code, ""};
}

}  // namespace

std::string DescribeRange(const dxl::ServoModel& model, const dxl::ControlItem& item) {
  const dxl::RawRange range = dxl::AcceptedRange(model, item);
  std::string text = "raw " + std::to_string(range.min) + " … " + std::to_string(range.max);
  if (item.unit == dxl::Unit::kRaw || item.unit == dxl::Unit::kBaudRate) return text;
  return text + " (" + Number(dxl::RawToUnits(model, item, range.min)) + " … " +
         Number(dxl::RawToUnits(model, item, range.max)) + Unit(item) + ")";
}

std::string DescribeRates(dxl::Protocol protocol) {
  std::string text;
  for (std::uint32_t rate : dxl::StandardBaudRates(protocol)) {
    text += (text.empty() ? "" : ", ") + std::to_string(rate);
  }
  return text + " bit/s";
}

CheckedValue CheckWriteValue(const dxl::ServoModel& model, const dxl::ControlItem& item,
                             const std::string& text, bool raw) {
  if (item.access != dxl::Access::kReadWrite) {
    return {std::nullopt, std::string(item.name) + " is read-only; nothing was written"};
  }
  if (raw) return CheckRaw(model, item, text);
  double value = 0;
  const auto parsed = std::from_chars(text.data(), text.data() + text.size(), value);
  if (parsed.ec != std::errc() || parsed.ptr != text.data() + text.size() ||
      !std::isfinite(value)) {
    return Refuse(model, item, "\"" + text + "\" is not a number");
  }
  if (item.unit == dxl::Unit::kBaudRate) return CheckBaud(model, item, value);
  const dxl::RawRange range = dxl::AcceptedRange(model, item);
  const double low = dxl::RawToUnits(model, item, range.min);
  const double high = dxl::RawToUnits(model, item, range.max);
  const std::optional<std::uint32_t> converted = dxl::UnitsToRaw(model, item, value);
  // Speeds saturate in UnitsToRaw, so the value itself is held against the range as well.
  if (!converted || *converted < range.min || *converted > range.max || value < low - 1e-9 ||
      value > high + 1e-9) {
    const std::string as_raw = converted ? " (raw " + std::to_string(*converted) + ")" : "";
    return Refuse(model, item, text + Unit(item) + as_raw + " is out of range");
  }
  return {*converted, ""};
}

}  // namespace handpick::dxl_tool

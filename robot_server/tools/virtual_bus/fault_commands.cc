#include "robot_server/tools/virtual_bus/fault_commands.h"

#include <fmt/format.h>

#include <charconv>
#include <sstream>
#include <vector>

namespace handpick::hardware::dynamixel {
namespace {

std::vector<std::string> Words(std::string_view line) {
  std::istringstream in{std::string(line)};
  std::vector<std::string> words;
  for (std::string word; in >> word;) words.push_back(word);
  return words;
}

bool ParseSwitch(const std::string& word, bool* on) {
  if (word == "on")
    *on = true;
  else if (word == "off")
    *on = false;
  else
    return false;
  return true;
}

// "5ms", "300us", "0" → microseconds.
bool ParseDelayUs(const std::string& word, std::uint32_t* us) {
  std::uint32_t value = 0;
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (ec != std::errc()) return false;
  const std::string_view unit(end, word.data() + word.size() - end);
  if (unit == "ms")
    value *= 1000;
  else if (unit != "us" && !unit.empty())
    return false;
  *us = value;
  return true;
}

std::string Status(VirtualServoBus& bus) {
  std::string out = fmt::format("corrupt {}\n", bus.corrupt_probability());
  for (VirtualServo& servo : bus.servos()) {
    const ServoFaults& f = servo.faults();
    out += fmt::format(
        "id {} {} position {:.0f} goal {} torque {} temperature {:.1f} silent {} wrongid {} "
        "overload {} overheat {} delay_us {} baud {} plugged {}\n",
        servo.id(), servo.model().name, servo.position_ticks(), servo.Get(Item::kGoalPosition),
        servo.Get(Item::kTorqueEnable), servo.temperature_c(), f.silent, f.wrong_id, f.overload,
        f.overheat, f.extra_delay_us, servo.baud_bps(), !f.unplugged);
  }
  return out + "ok";
}

std::string ServoCommand(VirtualServoBus& bus, const std::vector<std::string>& w) {
  int id = -1;
  std::from_chars(w[1].data(), w[1].data() + w[1].size(), id);
  VirtualServo* servo = id >= 0 && id <= 252 ? bus.Find(static_cast<std::uint8_t>(id)) : nullptr;
  if (servo == nullptr) return "error: no servo with id " + w[1] + " on this bus";
  ServoFaults& faults = servo->faults();
  bool on = false;
  if (w[0] == "fault" && w.size() == 4 && ParseSwitch(w[3], &on)) {
    if (w[2] == "overload")
      faults.overload = on;
    else if (w[2] == "overheat")
      faults.overheat = on;
    else
      return "error: unknown fault \"" + w[2] + "\"; use overload or overheat";
    return "ok";
  }
  if (w[0] == "silent" && w.size() == 3 && ParseSwitch(w[2], &on)) return faults.silent = on, "ok";
  if (w[0] == "wrongid" && w.size() == 3 && ParseSwitch(w[2], &on)) {
    return faults.wrong_id = on, "ok";
  }
  if (w[0] == "delay" && w.size() == 3 && ParseDelayUs(w[2], &faults.extra_delay_us)) return "ok";
  double ticks = -1;
  if (w[0] == "move" && w.size() == 3 && (std::istringstream(w[2]) >> ticks) && ticks >= 0) {
    if (!servo->MoveByHand(ticks)) {
      return "error: id " + w[1] + " holds its position (torque on); switch its torque off first";
    }
    return "ok";
  }
  return "error: bad arguments; use fault ID overload|overheat on|off, silent ID on|off, "
         "wrongid ID on|off, delay ID 5ms, move ID TICKS";
}

// "plug N on|off": the N-th servo of the chain (1-based; ids may repeat among unplugged ones).
std::string PlugCommand(VirtualServoBus& bus, const std::vector<std::string>& w) {
  std::size_t place = 0;
  std::from_chars(w[1].data(), w[1].data() + w[1].size(), place);
  bool on = false;
  if (w.size() != 3 || !ParseSwitch(w[2], &on) || place < 1 || place > bus.servos().size()) {
    return "error: use plug N on|off with N the servo's place in --servos, 1 … " +
           std::to_string(bus.servos().size());
  }
  VirtualServo& servo = bus.servos()[place - 1];
  if (on) {
    const VirtualServo* other = bus.Find(servo.id());
    if (other != nullptr && other != &servo && other->baud_bps() == servo.baud_bps()) {
      return "error: servo " + w[1] + " has id " + std::to_string(servo.id()) +
             ", which a plugged servo already uses; unplug that one first";
    }
  }
  servo.faults().unplugged = !on;
  return "ok";
}

// Faults of what a servo reports as its position: "jump ID TICKS" (once), "reversed ID on|off".
std::string ReadingCommand(VirtualServoBus& bus, const std::vector<std::string>& w) {
  int id = -1;
  std::from_chars(w[1].data(), w[1].data() + w[1].size(), id);
  VirtualServo* servo = id >= 0 && id <= 252 ? bus.Find(static_cast<std::uint8_t>(id)) : nullptr;
  if (servo == nullptr) return "error: no servo with id " + w[1] + " on this bus";
  bool on = false;
  if (w[0] == "reversed" && ParseSwitch(w[2], &on)) return servo->SetReversedReading(on), "ok";
  std::int32_t ticks = 0;
  const auto [end, ec] = std::from_chars(w[2].data(), w[2].data() + w[2].size(), ticks);
  if (w[0] == "jump" && ec == std::errc() && end == w[2].data() + w[2].size() && ticks != 0) {
    return servo->faults().jump_ticks = ticks, "ok";
  }
  return "error: bad arguments; use jump ID TICKS (a non-zero tick offset on the next reading) "
         "or reversed ID on|off";
}

}  // namespace

std::string ApplyFaultCommand(VirtualServoBus& bus, std::string_view line) {
  const std::vector<std::string> w = Words(line);
  if (w.empty()) return "error: empty command";
  if (w[0] == "status" && w.size() == 1) return Status(bus);
  if (w[0] == "clear" && w.size() == 1) {
    for (VirtualServo& servo : bus.servos()) {
      servo.faults() = {.unplugged = servo.faults().unplugged};  // wiring is not a fault
    }
    bus.set_corrupt_probability(0);
    return "ok";
  }
  if (w[0] == "corrupt" && w.size() == 2) {
    double p = -1;
    std::istringstream(w[1]) >> p;
    if (!(p >= 0 && p <= 1)) return "error: corrupt needs a probability 0 … 1 per byte";
    bus.set_corrupt_probability(p);
    return "ok";
  }
  if ((w[0] == "fault" || w[0] == "silent" || w[0] == "wrongid" || w[0] == "delay" ||
       w[0] == "move") &&
      w.size() >= 3) {
    return ServoCommand(bus, w);
  }
  if (w[0] == "plug" && w.size() >= 2) return PlugCommand(bus, w);
  if ((w[0] == "jump" || w[0] == "reversed") && w.size() == 3) return ReadingCommand(bus, w);
  return "error: unknown command \"" + std::string(line) +
         "\"; commands: fault, silent, wrongid, delay, move, plug, corrupt, jump, reversed, "
         "clear, status";
}

}  // namespace handpick::hardware::dynamixel

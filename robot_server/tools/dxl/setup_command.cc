#include "robot_server/tools/dxl/setup_command.h"

#include <algorithm>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "robot_server/hardware/joint_servo_config.h"
#include "robot_server/tools/dxl/commands.h"
#include "robot_server/tools/dxl/servo_changes.h"
#include "shared/app/program.h"

namespace handpick::dxl_tool {
namespace {

using hardware::Joint;
using hardware::kJointCount;

constexpr int kFactoryId = 1;

// What one joint should become.
struct Target {
  Joint joint;
  int id;
  const dxl::ServoModel* model;
};

// A servo found on the bus: where it answered.
struct Located {
  int id;
  std::uint32_t baud;
  Found found;
};

std::vector<Target> Targets(const config::ServoBusConfig& bus) {
  std::vector<Target> targets;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const Joint joint = static_cast<Joint>(i);
    const config::JointServoConfig& servo = hardware::JointServoConfigOf(bus, joint);
    targets.push_back({joint, static_cast<int>(servo.id()), dxl::FindModel(servo.model())});
  }
  return targets;
}

// The rates to try: the bus's, the factory rates, then every standard rate of the protocol.
std::vector<std::uint32_t> CandidateRates(std::uint32_t bus_baud, dxl::Protocol protocol) {
  std::vector<std::uint32_t> rates = {bus_baud, 57600, 1000000};
  for (std::uint32_t rate : dxl::StandardBaudRates(protocol)) rates.push_back(rate);
  std::vector<std::uint32_t> unique;
  for (std::uint32_t rate : rates) {
    if (std::find(unique.begin(), unique.end(), rate) == unique.end()) unique.push_back(rate);
  }
  return unique;
}

// Search order: the likely ids (target, factory) where no servo set up earlier sits, then
// where one does (a new servo may have the factory id and rate an earlier one was given), then
// every id.
enum class Pass { kLikelyFree, kLikelyTaken, kEveryId };

bool Taken(const Options& options, const std::vector<Target>& done, int id, std::uint32_t rate) {
  return rate == options.baud &&
         std::any_of(done.begin(), done.end(), [&](const Target& t) { return t.id == id; });
}

std::vector<int> IdsToTry(Pass pass, const Target& target) {
  if (pass != Pass::kEveryId) return {target.id, kFactoryId};
  std::vector<int> ids;
  for (int id = 0; id <= 252; ++id) ids.push_back(id);
  return ids;
}

// The one servo on the bus, at any id and standard rate of the target's protocol.
std::optional<Located> FindLoneServo(const Options& options, const Target& target,
                                     const std::vector<Target>& done) {
  const std::vector<std::uint32_t> rates = CandidateRates(options.baud, target.model->protocol);
  for (const Pass pass : {Pass::kLikelyFree, Pass::kLikelyTaken, Pass::kEveryId}) {
    for (std::uint32_t rate : rates) {
      Link link(options, rate);
      for (int id : IdsToTry(pass, target)) {
        if (pass != Pass::kEveryId &&
            Taken(options, done, id, rate) != (pass == Pass::kLikelyTaken)) {
          continue;
        }
        // The sweep over every id is a survey, as in scan.
        const int tries = pass == Pass::kEveryId ? kSurveyTries : kProbeTries;
        if (auto found = Probe(link, {target.model->protocol}, id, tries)) {
          return Located{id, rate, *found};
        }
      }
    }
  }
  return std::nullopt;
}

// Refuses when a servo set up earlier still answers: "only the next servo" was not connected.
void RequireAlone(const Options& options, const Target& target, const std::vector<Target>& done) {
  Link link(options, options.baud);
  for (const Target& other : done) {
    if (other.id != target.id && Probe(link, Protocols("auto"), other.id)) {
      throw std::runtime_error("the " + JointText(other.joint) + " servo (id " +
                               std::to_string(other.id) +
                               ") is still connected; connect only "
                               "the " +
                               JointText(target.joint) + " servo and run setup again");
    }
  }
}

void SetUpJoint(const Options& options, const Target& target, const std::vector<Target>& done,
                Prompter& prompter) {
  prompter.WaitForEnter("Connect ONLY the " + JointText(target.joint) + " servo (" +
                        std::string(target.model->display) +
                        ") to the bus and power it; "
                        "unplug every other servo.");
  const auto located = FindLoneServo(options, target, done);
  if (!located) {
    throw std::runtime_error("no " + std::string(target.model->display) + " answers on " +
                             options.device +
                             " at any id or rate; check the cable, the "
                             "servo's power and servo_bus." +
                             JointText(target.joint) + ".model");
  }
  if (located->found.model != target.model) {
    throw std::runtime_error("the servo connected is model number " +
                             std::to_string(located->found.info.model_number) + ", but servo_bus." +
                             JointText(target.joint) + ".model is " +
                             std::string(target.model->name) + "; connect the " +
                             JointText(target.joint) + " servo or fix the model");
  }
  if (!Taken(options, done, located->id, located->baud)) RequireAlone(options, target, done);
  Options here = options;
  here.baud = located->baud;
  here.id = located->id;
  if (located->id != target.id) {
    ChangeId(here, target.id, prompter);
    here.id = target.id;
  }
  if (located->baud != options.baud) ChangeBaud(here, options.baud, prompter);
  RequireAlone(options, target, done);
  prompter.Say("  " + JointText(target.joint) + ": id " + std::to_string(target.id) + " at " +
               std::to_string(options.baud) + " bit/s (found at id " + std::to_string(located->id) +
               ", " + std::to_string(located->baud) + " bit/s)");
}

// With every servo connected: each answers at its id with its model.
void CheckChain(const Options& options, const std::vector<Target>& targets) {
  Link link(options, options.baud);
  std::string missing;
  for (const Target& target : targets) {
    const auto found = Probe(link, {target.model->protocol}, target.id);
    if (!found || found->model != target.model) {
      missing += " " + JointText(target.joint) + " (id " + std::to_string(target.id) + ")";
    }
  }
  if (!missing.empty()) {
    throw std::runtime_error("with all servos connected these do not answer as configured:" +
                             missing + "; check the daisy-chain cables and run setup again");
  }
}

std::string Snippet(const Options& options, const std::vector<Target>& targets) {
  std::ostringstream out;
  out << "servo_bus {\n  backend: \"dynamixel\"\n  device: \"" << options.device << "\"\n"
      << "  baud: " << options.baud << "\n";
  for (const Target& target : targets) {
    out << "  " << JointText(target.joint) << " { id: " << target.id << " model: \""
        << target.model->name << "\" }\n";
  }
  out << "}";
  return out.str();
}

}  // namespace

void AddSetupCommand(CLI::App& app, GuidedOptions& /*guided*/) {
  app.add_subcommand(
      "setup",
      "Guided set-up of new servos, one at a time: for each joint (waist, shoulder, elbow,\n"
      "wrist_pitch) you connect only that servo and press Enter; it is found at any id and\n"
      "rate and given servo_bus.<joint>.id and servo_bus.baud. Then, with all servos\n"
      "connected, the chain is checked and the servo_bus configuration snippet printed.");
}

int Setup(const Options& options, const GuidedOptions& /*guided*/,
          const config::RobotConfig& config, Prompter& prompter) {
  const std::vector<Target> targets = Targets(config.servo_bus());
  if (!prompter.Confirm("Set up " + std::to_string(targets.size()) + " servos on " +
                        options.device + " at " + std::to_string(options.baud) +
                        " bit/s? Each keeps its new id and rate after power-off.")) {
    throw std::runtime_error("setup not confirmed; nothing was written");
  }
  Prompter confirmed(std::cin, std::cerr, true);  // the whole set-up was confirmed once
  std::vector<Target> done;
  for (const Target& target : targets) {
    SetUpJoint(options, target, done, confirmed);
    done.push_back(target);
  }
  prompter.WaitForEnter("Connect ALL servos in their chain and power them.");
  CheckChain(options, targets);
  prompter.Say("all " + std::to_string(targets.size()) + " servos answer; configuration:");
  nlohmann::json result = nlohmann::json::array();
  for (const Target& target : targets) {
    result.push_back(
        {{"joint", JointText(target.joint)}, {"id", target.id}, {"model", target.model->name}});
  }
  Emit(options, {{"baud", options.baud}, {"device", options.device}, {"servos", result}},
       Snippet(options, targets));
  return app::kExitOk;
}

}  // namespace handpick::dxl_tool

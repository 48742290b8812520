#include "robot_server/tools/dxl/servo_changes.h"

#include <stdexcept>
#include <string>

#include "robot_server/tools/dxl/write_check.h"

namespace handpick::dxl_tool {
namespace {

std::string Describe(const Found& found) {
  return found.model ? std::string(found.model->display)
                     : "model number " + std::to_string(found.info.model_number);
}

[[noreturn]] void NotConfirmed(const std::string& what) {
  throw std::runtime_error(what + " not confirmed; nothing was written");
}

std::string IdText(int id) { return "id " + std::to_string(id); }

}  // namespace

Found ChangeId(const Options& options, int new_id, Prompter& prompter) {
  Link link(options, options.baud);
  const Found found = Identify(link, options);
  const dxl::ServoModel& model = RequireModel(found, options.id);
  const dxl::ControlItem& item = model.Get(dxl::Item::kId);
  const CheckedValue value = CheckWriteValue(model, item, std::to_string(new_id), true);
  if (!value.raw) throw std::invalid_argument(value.refusal);
  if (new_id == options.id) {
    throw std::invalid_argument("the servo already has " + IdText(new_id) +
                                "; nothing was written");
  }
  if (const auto other = Probe(link, Protocols("auto"), new_id)) {
    throw std::invalid_argument(IdText(new_id) + " is already taken by a " + Describe(*other) +
                                " on this bus; two servos with one id answer together and "
                                "neither can be used. Pick a free id (handpick-dxl scan lists "
                                "the ones in use); nothing was written");
  }
  if (!prompter.Confirm("Change " + IdText(options.id) + " (" + Describe(found) + ") to " +
                        IdText(new_id) + "? The servo keeps it after power-off.")) {
    NotConfirmed("id change");
  }
  // The acknowledgement may carry either id: success is the new id answering.
  (void)dxl::WriteItem(link.get(), found.protocol, static_cast<std::uint8_t>(options.id), item,
                       *value.raw);
  const auto moved = Probe(link, {found.protocol}, new_id);
  if (!moved) {
    throw std::runtime_error("wrote " + IdText(new_id) + " to " + IdText(options.id) +
                             ", but nothing answers at " + IdText(new_id) +
                             "; run handpick-dxl scan to find the servo");
  }
  return *moved;
}

void ChangeBaud(const Options& options, std::uint32_t bps, Prompter& prompter) {
  Found found{};
  std::uint32_t code = 0;
  {
    Link link(options, options.baud);
    found = Identify(link, options);
    const dxl::ServoModel& model = RequireModel(found, options.id);
    const CheckedValue value =
        CheckWriteValue(model, model.Get(dxl::Item::kBaudRate), std::to_string(bps), false);
    if (!value.raw) throw std::invalid_argument(value.refusal);
    code = *value.raw;
    if (dxl::BpsToBaudCode(found.protocol, options.baud) == code) {
      throw std::invalid_argument(IdText(options.id) + " already runs at " + std::to_string(bps) +
                                  " bit/s; nothing was written");
    }
  }
  {
    Link there(options, bps);
    if (const auto other = Probe(there, Protocols("auto"), options.id)) {
      throw std::invalid_argument("at " + std::to_string(bps) + " bit/s " + IdText(options.id) +
                                  " is already taken by a " + Describe(*other) +
                                  "; moving this servo there would make two servos share an "
                                  "id. Give one of them another id first (set-id); nothing "
                                  "was written");
    }
  }
  if (!prompter.Confirm("Change the baud rate of " + IdText(options.id) + " (" + Describe(found) +
                        ") from " + std::to_string(options.baud) + " to " + std::to_string(bps) +
                        " bit/s? The servo keeps it after power-off, and answers only at the "
                        "new rate (--baud " +
                        std::to_string(bps) + ").")) {
    NotConfirmed("baud rate change");
  }
  {
    Link link(options, options.baud);
    // A servo may switch before its acknowledgement is out: success is answering at `bps`.
    (void)dxl::WriteItem(link.get(), found.protocol, static_cast<std::uint8_t>(options.id),
                         found.model->Get(dxl::Item::kBaudRate), code);
  }
  Link there(options, bps);
  if (!Probe(there, {found.protocol}, options.id)) {
    throw std::runtime_error("wrote the rate code for " + std::to_string(bps) + " bit/s, but " +
                             IdText(options.id) +
                             " does not answer at that rate; find it with "
                             "handpick-dxl scan --bauds all");
  }
}

}  // namespace handpick::dxl_tool

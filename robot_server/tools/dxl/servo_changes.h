// The two changes that can make a servo unreachable or clash with another — a new id, a new
// baud rate — each checked on the bus before it is made and verified after.
#pragma once

#include <cstdint>

#include "robot_server/tools/dxl/dxl_bus.h"
#include "robot_server/tools/dxl/prompt.h"

namespace handpick::dxl_tool {

// Gives servo options.id the id `new_id`. Refused (std::invalid_argument, nothing written)
// when `new_id` is invalid or equal, or when a servo already answers at `new_id`; asks for
// confirmation; std::runtime_error when the servo does not answer at the new id afterwards.
// Returns the servo as found at its new id.
Found ChangeId(const Options& options, int new_id, Prompter& prompter);

// Moves servo options.id (at options.baud) to `bps`. Refused when the model cannot use the
// rate, the servo is already at it, or a servo with the same id already answers at `bps`;
// asks for confirmation; verifies that the servo answers at `bps`.
void ChangeBaud(const Options& options, std::uint32_t bps, Prompter& prompter);

}  // namespace handpick::dxl_tool

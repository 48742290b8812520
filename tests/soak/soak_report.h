// Printing of soak results: the robot's memory and loop timing, and the station's end-to-end
// latency, as a table on stdout or one JSON object.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "tests/soak/soak_session.h"

namespace handpick::soak {

// RSS, loop timing and latency of one phase as JSON.
nlohmann::json PhaseJson(const PhaseResult& phase, double nominal_period_us);

// One table row per figure of `phase` under the heading `title`.
void PrintPhase(const std::string& title, const PhaseResult& phase, double nominal_period_us);

// The station summary's end-to-end latency p99 (capture -> goal write), ms.
double LatencyP99Ms(const PhaseResult& phase);

}  // namespace handpick::soak

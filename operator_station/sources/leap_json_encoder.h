// Writes HandFrames as Leap v2 WebSocket (protocol version 6) JSON lines: the fields the
// recording source reads, so a recording made by handpick replays like a service recording.
#pragma once

#include <string>
#include <string_view>

#include "operator_station/sources/leap_service_gestures.h"
#include "shared/hand/hand_frame.h"

namespace handpick::sources {

// The version header line (without newline) of a recording called `name`.
std::string EncodeLeapJsonHeader(std::string_view name);

// One frame as a JSON line (without newline); `gestures` may be null. Positions in mm,
// velocities in mm/s, timestamp in µs, timeVisible in seconds as the service sends it.
std::string EncodeLeapJsonFrame(const hand::HandFrame& frame, const LeapServiceGestures* gestures);

}  // namespace handpick::sources

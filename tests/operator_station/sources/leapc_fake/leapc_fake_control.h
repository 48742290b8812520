// Scripting of the LeapC test double: tests queue the messages LeapPollConnection returns, and
// read back how the adapter used the connection.
#pragma once

#include <cstdint>
#include <vector>

#include "LeapC.h"

namespace leapc_fake {

// Forgets every queued message and counter; the next LeapCreateConnection returns `create`.
void Reset(eLeapRS create = eLeapRS_Success);

// Queues a tracking event with `hands` (copied; pHands and nHands are filled in).
void PushTracking(std::int64_t frame_id, std::int64_t timestamp_us, std::vector<LEAP_HAND> hands);
// Queues a message without payload other than its type (connection, device, lost events).
void PushEvent(eLeapEventType type);
// Queues a LeapPollConnection failure returning `result`.
void PushPollResult(eLeapRS result);

// What the adapter did.
int connections_created();
int connections_opened();
int connections_closed();
int connections_destroyed();
int polls();

// A hand with plausible values: id, side, palm at `palm_mm`, fingers spread ahead of it.
LEAP_HAND MakeHand(std::uint32_t id, eLeapHandType type, float x_mm, float y_mm, float z_mm);

}  // namespace leapc_fake

// Invariants shared by the Dynamixel fuzz targets: a decoded packet is well-formed, and it
// survives encode -> decode unchanged (byte stuffing and checksums included).
#pragma once

#include "robot_server/hardware/dynamixel/protocol.h"

namespace handpick::fuzz {

// True when `a` and `b` carry the same protocol, id, instruction, error and parameters.
bool SamePacket(const hardware::dynamixel::Packet& a, const hardware::dynamixel::Packet& b);

// True for the frames the wire cannot tell from the other kind: a 1.0 status from the broadcast
// id and a 2.0 instruction coded 0x55 (the status code); decoders skip them as a whole frame.
bool IsAmbiguousFrame(const hardware::dynamixel::Packet& packet,
                      hardware::dynamixel::PacketKind kind);

// Aborts unless `packet` has at most kMaxParams parameters and re-encodes as `kind` into a frame
// that ParseFrame decodes back into the same packet.
void CheckRoundTrip(const hardware::dynamixel::Packet& packet,
                    hardware::dynamixel::PacketKind kind);

}  // namespace handpick::fuzz

// The LeapC functions the test double defines, under their LeapC names (C linkage), over the
// product's own declaration of the API's types.
#pragma once

#include <cstdint>

#include "operator_station/sources/leapc_api.h"

extern "C" {

eLeapRS LeapCreateConnection(const LEAP_CONNECTION_CONFIG* pConfig, LEAP_CONNECTION* phConnection);
eLeapRS LeapOpenConnection(LEAP_CONNECTION hConnection);
eLeapRS LeapPollConnection(LEAP_CONNECTION hConnection, std::uint32_t timeout,
                           LEAP_CONNECTION_MESSAGE* evt);
void LeapCloseConnection(LEAP_CONNECTION hConnection);
void LeapDestroyConnection(LEAP_CONNECTION hConnection);
std::int64_t LeapGetNow(void);

}  // extern "C"

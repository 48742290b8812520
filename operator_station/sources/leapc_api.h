// The subset of Ultraleap's LeapC C API (SDK 5 and 6) that leapc_source.cc uses, declared from
// the API's public documentation (names, field order, units: millimetres, mm/s, microseconds),
// so the station builds without the SDK and loads libLeapC.so at run time (leapc_library.h).
// Only the array forms of LeapC's unions are declared (LEAP_VECTOR::v, LEAP_HAND::digits,
// LEAP_DIGIT::bones); they share the real unions' layout. The test double in
// tests/operator_station/sources/leapc_fake implements these functions under their LeapC names.
#pragma once

#include <cstdint>

extern "C" {

typedef enum _eLeapRS : std::int32_t {
  eLeapRS_Success = 0x00000000,
  eLeapRS_UnknownError = static_cast<std::int32_t>(0xE2010000),
  eLeapRS_InvalidArgument = static_cast<std::int32_t>(0xE2010001),
  eLeapRS_Timeout = static_cast<std::int32_t>(0xE2010004),
  eLeapRS_NotConnected = static_cast<std::int32_t>(0xE2010005),
  eLeapRS_NotAvailable = static_cast<std::int32_t>(0xE2030002),
} eLeapRS;

typedef enum _eLeapEventType : std::int32_t {
  eLeapEventType_None = 0,
  eLeapEventType_Connection = 1,
  eLeapEventType_ConnectionLost = 2,
  eLeapEventType_Device = 3,
  eLeapEventType_DeviceFailure = 4,
  eLeapEventType_Policy = 5,
  eLeapEventType_Tracking = 0x100,
  eLeapEventType_DeviceLost = 0x104,
} eLeapEventType;

typedef enum _eLeapHandType : std::int32_t {
  eLeapHandType_Left = 0,
  eLeapHandType_Right = 1,
} eLeapHandType;

typedef struct _LEAP_CONNECTION* LEAP_CONNECTION;
typedef struct _LEAP_DEVICE* LEAP_DEVICE;

typedef struct _LEAP_CONNECTION_CONFIG {
  std::uint32_t size;
  std::uint32_t flags;
  const char* server_namespace;
} LEAP_CONNECTION_CONFIG;

typedef struct _LEAP_VECTOR {
  float v[3];
} LEAP_VECTOR;

typedef struct _LEAP_QUATERNION {
  float v[4];
} LEAP_QUATERNION;

typedef struct _LEAP_BONE {
  LEAP_VECTOR prev_joint;
  LEAP_VECTOR next_joint;
  float width;
  LEAP_QUATERNION rotation;
} LEAP_BONE;

// bones[0] metacarpal … bones[3] distal; distal.next_joint is the fingertip.
typedef struct _LEAP_DIGIT {
  std::int32_t finger_id;
  LEAP_BONE bones[4];
  std::uint32_t is_extended;
} LEAP_DIGIT;

typedef struct _LEAP_PALM {
  LEAP_VECTOR position;
  LEAP_VECTOR stabilized_position;
  LEAP_VECTOR velocity;
  LEAP_VECTOR normal;
  float width;
  LEAP_VECTOR direction;
  LEAP_QUATERNION orientation;
} LEAP_PALM;

typedef struct _LEAP_HAND {
  std::uint32_t id;
  std::uint32_t flags;
  eLeapHandType type;
  float confidence;
  std::uint64_t visible_time;  // µs
  float pinch_distance;
  float grab_angle;
  float pinch_strength;
  float grab_strength;
  LEAP_PALM palm;
  LEAP_DIGIT digits[5];  // thumb, index, middle, ring, pinky
  LEAP_BONE arm;
} LEAP_HAND;

typedef struct _LEAP_FRAME_HEADER {
  void* reserved;
  std::int64_t frame_id;
  std::int64_t timestamp;  // µs, LeapGetNow() clock
} LEAP_FRAME_HEADER;

typedef struct _LEAP_TRACKING_EVENT {
  LEAP_FRAME_HEADER info;
  std::int64_t tracking_frame_id;
  std::uint32_t nHands;
  LEAP_HAND* pHands;
  float framerate;
} LEAP_TRACKING_EVENT;

typedef struct _LEAP_DEVICE_REF {
  void* handle;
  std::uint32_t id;
} LEAP_DEVICE_REF;

typedef struct _LEAP_DEVICE_EVENT {
  std::uint32_t flags;
  LEAP_DEVICE_REF device;
  std::uint32_t status;
} LEAP_DEVICE_EVENT;

typedef struct _LEAP_DEVICE_FAILURE_EVENT {
  std::uint32_t status;
  LEAP_DEVICE hDevice;
} LEAP_DEVICE_FAILURE_EVENT;

typedef struct _LEAP_CONNECTION_EVENT {
  std::uint32_t flags;
} LEAP_CONNECTION_EVENT;

typedef struct _LEAP_CONNECTION_LOST_EVENT {
  std::uint32_t flags;
} LEAP_CONNECTION_LOST_EVENT;

typedef struct _LEAP_CONNECTION_MESSAGE {
  std::uint32_t size;
  eLeapEventType type;
  union {
    const void* pointer;
    const LEAP_CONNECTION_EVENT* connection_event;
    const LEAP_CONNECTION_LOST_EVENT* connection_lost_event;
    const LEAP_DEVICE_EVENT* device_event;
    const LEAP_DEVICE_FAILURE_EVENT* device_failure_event;
    const LEAP_TRACKING_EVENT* tracking_event;
  };
  std::uint32_t device_id;
} LEAP_CONNECTION_MESSAGE;

}  // extern "C"

namespace handpick::sources {

// The LeapC functions the adapter calls, as found in the loaded library.
struct LeapCFunctions {
  eLeapRS (*create_connection)(const LEAP_CONNECTION_CONFIG* config, LEAP_CONNECTION* connection);
  eLeapRS (*open_connection)(LEAP_CONNECTION connection);
  // Waits at most `timeout_ms` for the next message.
  eLeapRS (*poll_connection)(LEAP_CONNECTION connection, std::uint32_t timeout_ms,
                             LEAP_CONNECTION_MESSAGE* message);
  void (*close_connection)(LEAP_CONNECTION connection);
  void (*destroy_connection)(LEAP_CONNECTION connection);
};

}  // namespace handpick::sources

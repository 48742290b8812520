// The scripted LeapC test double: LeapPollConnection pops queued messages; an empty queue is
// a timeout, returned at once so tests do not wait.
#include <deque>
#include <variant>

#include "LeapC.h"
#include "leapc_fake_control.h"

struct _LEAP_CONNECTION {
  int unused = 0;
};

namespace leapc_fake {
namespace {

// One queued reply of LeapPollConnection, owning its payload.
struct Scripted {
  eLeapRS result = eLeapRS_Success;
  eLeapEventType type = eLeapEventType_None;
  std::vector<LEAP_HAND> hands;
  LEAP_TRACKING_EVENT tracking{};
  LEAP_DEVICE_EVENT device{};
  LEAP_CONNECTION_EVENT connection{};
};

struct State {
  eLeapRS create_result = eLeapRS_Success;
  std::deque<Scripted> queue;
  Scripted current;  // the payload of the last message returned stays valid until next poll
  _LEAP_CONNECTION connection;
  int created = 0, opened = 0, closed = 0, destroyed = 0, polls = 0;
};

State& S() {
  static State state;
  return state;
}

}  // namespace

void Reset(eLeapRS create) {
  S() = State{};
  S().create_result = create;
}

void PushTracking(std::int64_t frame_id, std::int64_t timestamp_us, std::vector<LEAP_HAND> hands) {
  Scripted item;
  item.type = eLeapEventType_Tracking;
  item.hands = std::move(hands);
  item.tracking.info.frame_id = frame_id;
  item.tracking.info.timestamp = timestamp_us;
  item.tracking.tracking_frame_id = frame_id;
  item.tracking.framerate = 110.0F;
  S().queue.push_back(std::move(item));
}

void PushEvent(eLeapEventType type) {
  Scripted item;
  item.type = type;
  S().queue.push_back(std::move(item));
}

void PushPollResult(eLeapRS result) {
  Scripted item;
  item.result = result;
  S().queue.push_back(std::move(item));
}

int connections_created() { return S().created; }
int connections_opened() { return S().opened; }
int connections_closed() { return S().closed; }
int connections_destroyed() { return S().destroyed; }
int polls() { return S().polls; }

LEAP_HAND MakeHand(std::uint32_t id, eLeapHandType type, float x_mm, float y_mm, float z_mm) {
  LEAP_HAND hand{};
  hand.id = id;
  hand.type = type;
  hand.confidence = 1.0F;
  hand.palm.position = {{x_mm, y_mm, z_mm}};
  hand.palm.stabilized_position = hand.palm.position;
  hand.palm.normal = {{0.0F, -1.0F, 0.0F}};
  hand.palm.direction = {{0.0F, 0.0F, -1.0F}};
  for (int f = 0; f < 5; ++f) {
    LEAP_DIGIT& digit = hand.digits[f];
    digit.finger_id = static_cast<std::int32_t>(id * 10 + f);
    digit.is_extended = 1;
    digit.bones[3].next_joint = {{x_mm - 40.0F + 20.0F * f, y_mm, z_mm - 80.0F}};
  }
  return hand;
}

}  // namespace leapc_fake

using leapc_fake::S;

extern "C" {

eLeapRS LeapCreateConnection(const LEAP_CONNECTION_CONFIG*, LEAP_CONNECTION* phConnection) {
  if (phConnection == nullptr) return eLeapRS_InvalidArgument;
  if (S().create_result != eLeapRS_Success) return S().create_result;
  ++S().created;
  *phConnection = &S().connection;
  return eLeapRS_Success;
}

eLeapRS LeapOpenConnection(LEAP_CONNECTION hConnection) {
  if (hConnection == nullptr) return eLeapRS_InvalidArgument;
  ++S().opened;
  return eLeapRS_Success;
}

eLeapRS LeapPollConnection(LEAP_CONNECTION hConnection, std::uint32_t,
                           LEAP_CONNECTION_MESSAGE* evt) {
  if (hConnection == nullptr || evt == nullptr) return eLeapRS_InvalidArgument;
  ++S().polls;
  if (S().queue.empty()) return eLeapRS_Timeout;
  S().current = std::move(S().queue.front());
  S().queue.pop_front();
  leapc_fake::Scripted& item = S().current;
  if (item.result != eLeapRS_Success) return item.result;
  evt->size = sizeof(*evt);
  evt->type = item.type;
  evt->device_id = 1;
  item.tracking.nHands = static_cast<std::uint32_t>(item.hands.size());
  item.tracking.pHands = item.hands.data();
  if (item.type == eLeapEventType_Tracking) {
    evt->tracking_event = &item.tracking;
  } else if (item.type == eLeapEventType_Device || item.type == eLeapEventType_DeviceLost) {
    evt->device_event = &item.device;
  } else {
    evt->connection_event = &item.connection;
  }
  return eLeapRS_Success;
}

void LeapCloseConnection(LEAP_CONNECTION) { ++S().closed; }
void LeapDestroyConnection(LEAP_CONNECTION) { ++S().destroyed; }
std::int64_t LeapGetNow(void) { return 0; }

}  // extern "C"

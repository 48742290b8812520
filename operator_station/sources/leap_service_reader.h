// Reads the messages of the Leap tracking service's WebSocket, protocol version 6 (the Leap
// service 2–4 and Ultraleap's tracking WebSocket server): the version announcement
// {"version":6,"serviceVersion":"..."}, device events {"event":{"type":"deviceEvent",
// "state":{"attached":..,"streaming":..}}} (or the older "deviceConnect" with a boolean state),
// and tracking frames, which go through LeapJsonDecoder. Pure: no sockets, clocks or threads.
// Parsing allocates (it runs on the connection's thread); the outputs are fixed-size.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "operator_station/sources/leap_json_decoder.h"

namespace handpick::sources {

// What the service said about its device.
struct LeapDeviceReport {
  bool attached = false;   // plugged in and seen by the service
  bool streaming = false;  // sending tracking frames
};

class LeapServiceReader {
 public:
  enum class Kind : std::uint8_t {
    kVersion,      // the version announcement: service_version() holds the service's version
    kDevice,       // a device event: device() holds the new state
    kFrame,        // a tracking frame in the outputs
    kIgnored,      // a well-formed message this station has no use for (other event types)
    kMalformed,    // refused: error() says why
    kUnsupported,  // announces a protocol version other than 6: error() says which
  };

  explicit LeapServiceReader(HandPreference preference) : decoder_(preference) {}

  // Reads one WebSocket text message. On kFrame, `frame` and `gestures` are overwritten
  // (receive_time_us is left to the caller).
  Kind Read(std::string_view message, hand::HandFrame* frame, LeapServiceGestures* gestures);

  // A new connection: forgets the service version and the per-hand history.
  void Reset();

  const LeapDeviceReport& device() const { return device_; }
  // The serviceVersion of the last announcement ("" before one, or when it had none).
  const std::string& service_version() const { return service_version_; }
  // Why the last message was refused.
  const std::string& error() const { return error_; }

 private:
  Kind ReadEvent(const nlohmann::json& event);
  Kind ReadDeviceState(const nlohmann::json& state);

  LeapJsonDecoder decoder_;
  LeapDeviceReport device_;
  std::string service_version_;
  std::string error_;
};

// The kind's name, for logs and tests.
std::string_view ToString(LeapServiceReader::Kind kind);

}  // namespace handpick::sources

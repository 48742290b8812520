// The byte link to a servo bus: a serial port in production, a gmock in bring-up tests.
// Calls never throw and never allocate; failures are IoStatus values, details in last_error().
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace handpick::hardware::dynamixel {

enum class IoStatus : std::uint8_t { kOk, kTimeout, kError };

class TransportInterface {
 public:
  using Clock = std::chrono::steady_clock;
  virtual ~TransportInterface() = default;

  virtual IoStatus Open() = 0;
  virtual void Close() = 0;
  virtual bool is_open() const = 0;
  // Writes every byte (blocking until the kernel took them).
  virtual IoStatus Write(std::span<const std::uint8_t> bytes) = 0;
  // Waits until at least one byte arrived or `deadline` passed; *received = bytes stored.
  virtual IoStatus Read(std::span<std::uint8_t> out, Clock::time_point deadline,
                        std::size_t* received) = 0;
  // Drops whatever was received and not read yet (late replies of a timed-out request).
  virtual void DiscardInput() = 0;
  virtual std::uint32_t baud() const = 0;
  // "dynamixel:/dev/ttyUSB0".
  virtual std::string_view name() const = 0;
  // What failed last, where, the errno text and what to do.
  virtual std::string_view last_error() const = 0;
};

}  // namespace handpick::hardware::dynamixel

// Errors as values for the DDS layer: a Cyclone return code with the operation that failed,
// and Result<T> for calls that also return a value. Nothing here allocates unless ToString()
// is called, so both are safe on the hot path.
#pragma once

#include <dds/dds.h>

#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace handpick::dds {

// The outcome of one DDS call: OK, or a Cyclone DDS_RETCODE_* with where it happened.
class [[nodiscard]] Status {
 public:
  // Success.
  Status() = default;
  // `code` is a dds_return_t (negative = error); `operation` and `topic` must be string
  // literals or otherwise outlive the Status (they are not copied).
  Status(dds_return_t code, const char* operation, const char* topic = "")
      : code_(code < 0 ? code : DDS_RETCODE_OK), operation_(operation), topic_(topic) {}

  bool ok() const { return code_ == DDS_RETCODE_OK; }
  explicit operator bool() const { return ok(); }
  // The Cyclone return code (DDS_RETCODE_OK, DDS_RETCODE_TIMEOUT, ...).
  dds_return_t code() const { return code_; }
  // Cyclone's text for the code ("Timeout", "Bad Parameter", ...).
  std::string_view message() const { return dds_strretcode(code_); }
  // The failed call, e.g. "dds_write".
  std::string_view operation() const { return operation_; }
  std::string_view topic() const { return topic_; }
  // "dds_write on handpick_target_pose failed: Timeout (code -10)"; allocates, for logs.
  std::string ToString() const;

 private:
  dds_return_t code_ = DDS_RETCODE_OK;
  const char* operation_ = "";
  const char* topic_ = "";
};

// A value or the Status of why there is none.
template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : value_(std::move(value)) {}  // NOLINT: implicit on purpose
  Result(Status error) : status_(error) {}       // NOLINT: implicit on purpose

  bool ok() const { return status_.ok(); }
  explicit operator bool() const { return ok(); }
  const Status& status() const { return status_; }
  // Only meaningful when ok().
  const T& value() const { return value_; }
  const T& operator*() const { return value_; }
  const T* operator->() const { return &value_; }

 private:
  Status status_;
  T value_{};
};

// Thrown at start-up only (creating participants, topics, readers, writers).
class DdsError : public std::runtime_error {
 public:
  DdsError(const std::string& what, dds_return_t code) : std::runtime_error(what), code_(code) {}
  dds_return_t code() const { return code_; }

 private:
  dds_return_t code_;
};

// Throws DdsError with `what_failed`, Cyclone's text and `what_to_do` when `rc` is negative;
// returns `rc` otherwise (an entity handle or a count).
dds_return_t ThrowIfError(dds_return_t rc, std::string_view what_failed,
                          std::string_view what_to_do);

}  // namespace handpick::dds

// Unique ownership of one Cyclone entity handle: deleted (with its children) on destruction.
#pragma once

#include <dds/dds.h>

#include <utility>

namespace handpick::dds {

class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t handle) : handle_(handle) {}
  ~Entity() { Reset(); }
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  Entity(Entity&& other) noexcept : handle_(std::exchange(other.handle_, 0)) {}
  Entity& operator=(Entity&& other) noexcept {
    if (this != &other) {
      Reset();
      handle_ = std::exchange(other.handle_, 0);
    }
    return *this;
  }

  // The raw handle for Cyclone C calls this layer does not wrap (0 when empty).
  dds_entity_t get() const { return handle_; }
  bool valid() const { return handle_ > 0; }

 private:
  void Reset() {
    if (handle_ > 0) dds_delete(handle_);
    handle_ = 0;
  }
  dds_entity_t handle_ = 0;
};

}  // namespace handpick::dds

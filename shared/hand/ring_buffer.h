// A fixed-capacity ring buffer: storage is allocated once at construction, pushing past the
// capacity overwrites the oldest element, so the per-frame path never allocates.
#pragma once

#include <cstddef>
#include <vector>

namespace handpick::hand {

template <typename T>
class RingBuffer {
 public:
  explicit RingBuffer(std::size_t capacity) : storage_(capacity == 0 ? 1 : capacity) {}

  // Appends `value`, dropping the oldest element when full.
  void Push(const T& value) {
    storage_[(head_ + size_) % storage_.size()] = value;
    if (size_ < storage_.size()) {
      ++size_;
    } else {
      head_ = (head_ + 1) % storage_.size();
    }
  }

  // The i-th element, oldest first (0 ≤ i < size()).
  const T& operator[](std::size_t i) const { return storage_[(head_ + i) % storage_.size()]; }
  const T& newest() const { return (*this)[size_ - 1]; }

  std::size_t size() const { return size_; }
  std::size_t capacity() const { return storage_.size(); }
  bool empty() const { return size_ == 0; }
  void Clear() { head_ = size_ = 0; }

 private:
  std::vector<T> storage_;
  std::size_t head_ = 0;
  std::size_t size_ = 0;
};

}  // namespace handpick::hand

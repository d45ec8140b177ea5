#pragma once
// A scratch array that lives on the stack up to N elements and on the heap past that: for
// const, thread-safe hot paths (a learner's q_values, called per step and from many threads
// by the transfer code) that need a few values without allocating on every call.

#include <array>
#include <cstddef>
#include <vector>

namespace game {

template <typename T, std::size_t N>
class ScratchBuffer {
 public:
  explicit ScratchBuffer(std::size_t size) : size_(size) {
    if (size > N) heap_.resize(size);
  }
  T* data() { return size_ > N ? heap_.data() : stack_.data(); }
  std::size_t size() const { return size_; }

 private:
  std::size_t size_;
  std::array<T, N> stack_;
  std::vector<T> heap_;
};

}  // namespace game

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
  explicit ScratchBuffer(std::size_t size) {
    if (size > N) heap_.resize(size);
  }
  T* data() { return heap_.empty() ? stack_.data() : heap_.data(); }

 private:
  std::array<T, N> stack_;
  std::vector<T> heap_;
};

}  // namespace game

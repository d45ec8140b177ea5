#pragma once
// The distance between two floats in units in the last place: how many floats lie between them
// (across zero too, -0 and +0 one apart), what the activations' error bounds are stated in.

#include <cmath>
#include <cstdint>
#include <cstring>

namespace game {

inline double ulps_between(float a, float b) {
  auto ordered = [](float f) {
    std::int32_t i;
    std::memcpy(&i, &f, sizeof(i));
    return i < 0 ? static_cast<std::int64_t>(INT32_MIN) - i : static_cast<std::int64_t>(i);
  };
  return std::fabs(static_cast<double>(ordered(a) - ordered(b)));
}

}  // namespace game

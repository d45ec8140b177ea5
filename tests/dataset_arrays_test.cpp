#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "data/dataset_arrays.h"
#include "util/errors.h"

namespace game {
namespace {

const TaskSpec kCar{"my-car", {{"x", -1.2, 0.6}, {"v", -0.07, 0.07}}, {"Left", "Neutral", "Right"}};

template <typename T>
ArrayView view(const std::vector<T>& values, std::vector<std::int64_t> shape, const char* dtype) {
  return {dtype, std::move(shape), values.data()};
}

TEST(DatasetArrays, StoresTheArraysAsTheFileFormatDoes) {
  const std::vector<double> states{-0.5, 0.0, -0.49, 0.01}, next{-0.49, 0.01, -0.47, 0.02};
  const std::vector<std::int64_t> actions{2, 0};
  const std::vector<std::uint8_t> terminated{0, 1};
  const TransitionDataset d = dataset_from_arrays(
      kCar, {view(states, {2, 2}, "<f8"), view(actions, {2}, "<i8"), view(next, {2, 2}, "<f8"), std::nullopt, view(terminated, {2}, "|b1")}, "test");
  EXPECT_EQ(d.size(), 2u);
  EXPECT_EQ(d.states, (std::vector<float>{-0.5F, 0.0F, -0.49F, 0.01F}));
  EXPECT_EQ(d.actions, actions);
  EXPECT_EQ(d.rewards, (std::vector<float>{0, 0}));  // rewards default to 0
  EXPECT_EQ(d.terminated, terminated);
  EXPECT_EQ(d.durations, (std::vector<std::int64_t>{1, 1}));
  EXPECT_EQ(d.collection, "arrays");
}

// The bounds hold at the array's precision: float32's nearest value to -1.2 lies just below
// -1.2 and is inside; a value below it, in either precision, is not.
TEST(DatasetArrays, BoundsHoldAtTheArraysPrecision) {
  const std::vector<std::int64_t> actions{1};
  auto refused = [&](const ArrayView& states) {
    try {
      dataset_from_arrays(kCar, {states, view(actions, {1}, "<i8"), states, std::nullopt, std::nullopt}, "test");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::vector<float> nearest{-1.2F, 0.07F}, below{std::nextafter(-1.2F, -2.0F), 0.0F};
  const std::vector<double> exact{-1.2, 0.07}, just_below{std::nextafter(-1.2, -2.0), 0.0};
  EXPECT_EQ(refused(view(nearest, {1, 2}, "<f4")), "");
  EXPECT_EQ(refused(view(exact, {1, 2}, "<f8")), "");
  EXPECT_NE(refused(view(below, {1, 2}, "<f4")).find("test: states[0] x is -1.2000001"), std::string::npos) << refused(view(below, {1, 2}, "<f4"));
  EXPECT_NE(refused(view(just_below, {1, 2}, "<f8")).find("outside the task's bounds [-1.2, 0.6]"), std::string::npos);
}

}  // namespace
}  // namespace game

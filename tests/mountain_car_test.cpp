// Mountain Car dynamics against values worked out from gym 0.26's formula (in Python floats):
//   v += (a - 1) * 0.001 - 0.0025 cos(3x); clip v to +-0.07; x += v; clip x to [-1.2, 0.6];
//   at x = -1.2 with v < 0, v = 0.

#include <gtest/gtest.h>

#include "envs/mountain_car.h"
#include "envs/registry.h"
#include "util/errors.h"

namespace game {
namespace {

constexpr int kLeft = 0, kNeutral = 1, kRight = 2;

std::vector<double> step_from(MountainCar& car, std::vector<double> start, int action, StepResult* out = nullptr) {
  car.reset_to(start);
  StepResult r = car.step(action);
  if (out) *out = r;
  return r.observation;
}

TEST(MountainCar2D, OneStepMatchesGymFormula) {
  MountainCar car(MountainCarConfig::mc2d());
  auto s = step_from(car, {-0.5, 0.0}, kRight);
  EXPECT_DOUBLE_EQ(s[0], -0.49917684300416926);
  EXPECT_DOUBLE_EQ(s[1], 0.0008231569958307428);
  s = step_from(car, {-0.5, 0.0}, kLeft);
  EXPECT_DOUBLE_EQ(s[0], -0.5011768430041692);
  EXPECT_DOUBLE_EQ(s[1], -0.0011768430041692573);
  s = step_from(car, {-0.3, 0.01}, kNeutral);
  EXPECT_DOUBLE_EQ(s[0], -0.29155402492067667);
  EXPECT_DOUBLE_EQ(s[1], 0.00844597507932334);
}

TEST(MountainCar2D, FiveStepsMatchGymFormula) {
  MountainCar car(MountainCarConfig::mc2d());
  car.reset_to({-0.5, 0.0});
  StepResult r;
  for (int i = 0; i < 5; ++i) r = car.step(kRight);
  EXPECT_DOUBLE_EQ(r.observation[0], -0.4878667790130396);
  EXPECT_DOUBLE_EQ(r.observation[1], 0.0039936699885738235);
  EXPECT_EQ(car.steps(), 5);
  EXPECT_EQ(r.reward, -1.0);
}

TEST(MountainCar2D, LeftWallStopsTheCar) {
  MountainCar car(MountainCarConfig::mc2d());
  auto s = step_from(car, {-1.19, -0.05}, kLeft);
  EXPECT_EQ(s[0], -1.2);
  EXPECT_EQ(s[1], 0.0);
}

TEST(MountainCar2D, RightWallClipsPositionButKeepsVelocity) {
  MountainCar car(MountainCarConfig::mc2d());
  auto s = step_from(car, {0.59, 0.05}, kRight);
  EXPECT_EQ(s[0], 0.6);
  EXPECT_DOUBLE_EQ(s[1], 0.05149472203652278);
}

TEST(MountainCar2D, VelocityIsClippedBothWays) {
  MountainCar car(MountainCarConfig::mc2d());
  auto s = step_from(car, {-1.0, 0.0695}, kRight);
  EXPECT_EQ(s[1], 0.07);
  EXPECT_DOUBLE_EQ(s[0], -0.9299999999999999);
  s = step_from(car, {-0.2, -0.0695}, kLeft);
  EXPECT_EQ(s[1], -0.07);
  EXPECT_DOUBLE_EQ(s[0], -0.27);
}

TEST(MountainCar2D, GoalNeedsPositionAndNonNegativeVelocity) {
  MountainCar car(MountainCarConfig::mc2d());
  StepResult r;
  step_from(car, {0.49, 0.02}, kNeutral, &r);  // reaches x = 0.5097 moving right
  EXPECT_TRUE(r.terminated);
  EXPECT_FALSE(r.truncated);
  step_from(car, {0.45, 0.06}, kRight, &r);
  EXPECT_TRUE(r.terminated);
  EXPECT_DOUBLE_EQ(r.observation[0], 0.5104524832822674);
  step_from(car, {0.499, 0.0}, kNeutral, &r);  // rolls back: x = 0.4988 < 0.5
  EXPECT_FALSE(r.terminated);
  // At the goal position but rolling back (only reachable from a given start): gym says no.
  step_from(car, {0.6, -0.01}, kNeutral, &r);
  EXPECT_GE(r.observation[0], 0.5);
  EXPECT_LT(r.observation[1], 0.0);
  EXPECT_FALSE(r.terminated);
}

TEST(MountainCar2D, TruncatesAtTheStepCap) {
  MountainCar car({1, 3, 0.0});
  car.reset_to({-0.5, 0.0});
  EXPECT_FALSE(car.step(kNeutral).truncated);
  EXPECT_FALSE(car.step(kNeutral).truncated);
  StepResult last = car.step(kNeutral);
  EXPECT_TRUE(last.truncated);
  EXPECT_FALSE(last.terminated);
}

TEST(MountainCar2D, ResetDrawsFromStartRangeReproducibly) {
  MountainCar a(MountainCarConfig::mc2d()), b(MountainCarConfig::mc2d());
  bool differs = false;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    auto s = a.reset(seed);
    EXPECT_GE(s[0], -0.6);
    EXPECT_LT(s[0], -0.4);
    EXPECT_EQ(s[1], 0.0);
    EXPECT_EQ(s, b.reset(seed));
    differs |= s != a.reset(seed + 1);
  }
  EXPECT_TRUE(differs);
}

TEST(MountainCar3D, AxesMoveIndependentlyWithTheirActions) {
  MountainCar car(MountainCarConfig::mc3d());
  // East pushes x like MC2D's Right; y feels only gravity (MC2D Neutral).
  car.reset_to({-0.5, 0.0, -0.3, 0.01});
  auto s = car.step(2).observation;
  EXPECT_DOUBLE_EQ(s[0], -0.49917684300416926);
  EXPECT_DOUBLE_EQ(s[1], 0.0008231569958307428);
  EXPECT_DOUBLE_EQ(s[2], -0.29155402492067667);
  EXPECT_DOUBLE_EQ(s[3], 0.00844597507932334);
  // South pushes y like Left; West pushes x like Left; North y like Right.
  car.reset_to({-0.3, 0.01, -0.5, 0.0});
  s = car.step(3).observation;
  EXPECT_DOUBLE_EQ(s[0], -0.29155402492067667);
  EXPECT_DOUBLE_EQ(s[2], -0.5011768430041692);
  car.reset_to({-0.5, 0.0, -0.5, 0.0});
  s = car.step(1).observation;
  EXPECT_DOUBLE_EQ(s[0], -0.5011768430041692);
  car.reset_to({-0.5, 0.0, -0.5, 0.0});
  s = car.step(4).observation;
  EXPECT_DOUBLE_EQ(s[2], -0.49917684300416926);
  EXPECT_DOUBLE_EQ(s[0], -0.5001768430041692);  // neutral x: gravity only
}

TEST(MountainCar3D, WallsAndClipsApplyPerAxis) {
  MountainCar car(MountainCarConfig::mc3d());
  car.reset_to({-1.19, -0.05, -0.2, -0.0695});
  auto s = car.step(3).observation;  // South: y pushed left, x neutral
  EXPECT_EQ(s[0], -1.2);
  EXPECT_EQ(s[1], 0.0);
  EXPECT_EQ(s[3], -0.07);
  EXPECT_DOUBLE_EQ(s[2], -0.27);
}

TEST(MountainCar3D, GoalNeedsBothAxes) {
  MountainCar car(MountainCarConfig::mc3d());
  car.reset_to({0.45, 0.06, -0.5, 0.0});
  EXPECT_FALSE(car.step(2).terminated);  // x reaches the goal, y does not
  car.reset_to({0.6, 0.0, 0.45, 0.06});
  StepResult r = car.step(4);
  EXPECT_TRUE(r.terminated);
  EXPECT_EQ(r.reward, -1.0);
}

TEST(MountainCar3D, MetadataNamesVariablesAndActions) {
  auto env = make_environment("mc3d");
  const auto& spec = env->spec();
  ASSERT_EQ(spec.num_state_variables(), 4);
  EXPECT_EQ(spec.state_variables[0].name, "x");
  EXPECT_EQ(spec.state_variables[1].name, "x_dot");
  EXPECT_EQ(spec.state_variables[2].name, "y");
  EXPECT_EQ(spec.state_variables[3].name, "y_dot");
  EXPECT_EQ(spec.state_variables[1].low, -0.07);
  EXPECT_EQ(spec.state_variables[2].high, 0.6);
  EXPECT_EQ(spec.actions, (std::vector<std::string>{"Neutral", "West", "East", "South", "North"}));
  EXPECT_EQ(make_environment("mc2d")->spec().actions, (std::vector<std::string>{"Left", "Neutral", "Right"}));
  EXPECT_DOUBLE_EQ(spec.scale(0, -1.2), 0.0);
  EXPECT_DOUBLE_EQ(spec.scale(1, 0.07), 1.0);
}

TEST(MountainCar, RejectsBadInput) {
  MountainCar car(MountainCarConfig::mc3d());
  EXPECT_THROW(car.reset_to({-0.5, 0.0}), InputError);
  EXPECT_THROW(car.reset_to({-1.3, 0.0, -0.5, 0.0}), InputError);
  EXPECT_THROW(car.reset_to({-0.5, 0.08, -0.5, 0.0}), InputError);
  car.reset(1);
  EXPECT_THROW(car.step(5), InputError);
  EXPECT_THROW(car.step(-1), InputError);
  EXPECT_THROW(make_environment("mc4d"), InputError);
  EXPECT_THROW(MountainCar({3, 10, 0.0}), InputError);
}

}  // namespace
}  // namespace game

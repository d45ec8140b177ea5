// Whether a learning curve keeps falling: block means of the threshold window.

#include <gtest/gtest.h>

#include "stats/curve_shape.h"
#include "util/errors.h"

namespace game {
namespace {

TEST(CurveShape, FallsOnlyWhenNoBlockRisesAboveTheFirst) {
  // Blocks of 2: 10, 8, 6 -> falls.
  const CurveShape down = curve_shape({11, 9, 9, 7, 7, 5, 100}, 2, 6);
  EXPECT_EQ(down.episodes, 6u);
  EXPECT_EQ(down.blocks, (std::vector<double>{10, 8, 6}));
  EXPECT_TRUE(down.falls);
  EXPECT_EQ(down.worst_block, 0u);
  // A good start that is unlearned before it recovers: 10, 12, 9 -> does not fall.
  const CurveShape bump = curve_shape({10, 10, 12, 12, 9, 9}, 2, 100);
  EXPECT_EQ(bump.episodes, 6u);  // capped at the curve
  EXPECT_FALSE(bump.falls);
  EXPECT_EQ(bump.worst_block, 1u);
  EXPECT_DOUBLE_EQ(bump.worst, 12);
  // Rounded down to whole blocks; a flat curve does not fall.
  EXPECT_EQ(curve_shape({5, 5, 5, 5, 5}, 2, 5).episodes, 4u);
  EXPECT_FALSE(curve_shape({5, 5, 5, 5}, 2, 4).falls);
  EXPECT_THROW(curve_shape({1, 2}, 3, 2), InputError);
  EXPECT_THROW(curve_shape({1, 2}, 0, 2), InputError);
}

}  // namespace
}  // namespace game

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "rl/joint_tile_coder.h"
#include "rl/per_variable_tile_coder.h"
#include "util/errors.h"
#include "util/random.h"

namespace game {
namespace {

TileCodingSpec joint(int tilings, std::vector<int> tiles, std::size_t table = 0) {
  return {TileCodingSpec::Layout::Joint, tilings, std::move(tiles), table};
}

int shared(std::vector<FeatureIndex> a, std::vector<FeatureIndex> b) {
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  std::vector<FeatureIndex> both;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(both));
  return static_cast<int>(both.size());
}

TEST(JointTileCoder, SameInputSameTilesOnePerTiling) {
  JointTileCoder coder(joint(8, {8, 8, 8, 8}));
  Rng rng(3);
  for (int i = 0; i < 100; ++i) {
    std::vector<double> s{rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform()};
    auto a = coder.active_features(s), b = coder.active_features(s);
    EXPECT_EQ(a, b);
    ASSERT_EQ(a.size(), 8u);
    for (int t = 0; t < 8; ++t) {
      EXPECT_GE(a[t], t * coder.tiles_per_tiling());  // dense: tiling t owns its own block
      EXPECT_LT(a[t], (t + 1) * coder.tiles_per_tiling());
    }
  }
  EXPECT_EQ(coder.tiles_per_tiling(), 9u * 9u * 9u * 9u);
  EXPECT_EQ(coder.num_features(), 8u * 6561u);
}

TEST(JointTileCoder, NearbyInputsShareMostTilesFarOnesNone) {
  JointTileCoder coder(joint(8, {8, 8}));
  Rng rng(5);
  int total_near = 0;
  for (int i = 0; i < 200; ++i) {
    std::vector<double> s{rng.uniform(0.1, 0.9), rng.uniform(0.1, 0.9)};
    std::vector<double> near{s[0] + 0.005, s[1] - 0.005};  // 4% of a tile
    std::vector<double> far{s[0] + 0.5 > 1 ? s[0] - 0.5 : s[0] + 0.5, s[1]};
    total_near += shared(coder.active_features(s), coder.active_features(near));
    EXPECT_EQ(shared(coder.active_features(s), coder.active_features(far)), 0);
  }
  EXPECT_GT(total_near / 200.0, 7.0);  // about 8 * (1 - 2 * 0.04)
}

TEST(JointTileCoder, OffsetsAreAsymmetricAsInTiles3) {
  // Tiling t displaces variable i by t * (2i + 1) / n of a tile: with n = 8 and 4 tiles, the
  // coordinate of variable i in tiling t steps up where floor(s * 32) + (t * (2i + 1) mod 8)
  // first reaches 8.
  for (int t = 0; t < 8; ++t) {
    for (int i = 0; i < 3; ++i) {
      const int displacement = (t * (2 * i + 1)) % 8;
      const double edge = (8 - displacement) / 32.0;
      EXPECT_EQ(tile_coordinate(edge - 1e-9, 4, 8, t, i), 0);
      EXPECT_EQ(tile_coordinate(edge + 1e-9, 4, 8, t, i), 1) << "tiling " << t << " variable " << i;
    }
  }
  // Through the coder itself: sweeping one variable at a time from 0 in steps of 1/32, the
  // step where tiling t's active tile changes is (8 - displacement) / 32, with displacement t for
  // variable 0 and 3t mod 8 for variable 1. The two variables' edges differ in 6 of the 8
  // tilings (t = 0 and 4 excepted): the displacement vectors are not on the diagonal, as
  // uniform offsets would put them.
  JointTileCoder coder(joint(8, {4, 4}));
  auto edge = [&](int t, int variable) {
    std::vector<double> s{0.5 / 32, 0.5 / 32};
    const FeatureIndex first = coder.active_features(s)[static_cast<std::size_t>(t)];
    for (int k = 1; k <= 8; ++k) {
      s[static_cast<std::size_t>(variable)] = (k + 0.5) / 32;
      if (coder.active_features(s)[static_cast<std::size_t>(t)] != first) return k;
    }
    return -1;
  };
  int off_diagonal = 0;
  for (int t = 0; t < 8; ++t) {
    EXPECT_EQ(edge(t, 0), 8 - t % 8) << "tiling " << t;
    EXPECT_EQ(edge(t, 1), 8 - (3 * t) % 8) << "tiling " << t;
    off_diagonal += edge(t, 0) != edge(t, 1);
  }
  EXPECT_EQ(off_diagonal, 6);
}

TEST(JointTileCoder, ClampsOutOfRangeInputsToEdgeTiles) {
  JointTileCoder coder(joint(4, {5, 5}));
  EXPECT_EQ(coder.active_features(std::vector<double>{-0.3, 1.7}), coder.active_features(std::vector<double>{0.0, 1.0}));
}

TEST(JointTileCoder, HashedTableStaysInRangeAndIsDeterministic) {
  JointTileCoder coder(joint(8, {10, 10, 10, 10}, 4096));
  EXPECT_TRUE(coder.hashed());
  EXPECT_EQ(coder.num_features(), 4096u);
  Rng rng(7);
  std::set<FeatureIndex> seen;
  for (int i = 0; i < 1000; ++i) {
    std::vector<double> s{rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform()};
    for (auto f : coder.active_features(s)) {
      EXPECT_LT(f, 4096u);
      seen.insert(f);
    }
    EXPECT_EQ(coder.active_features(s), coder.active_features(s));
  }
  EXPECT_GT(seen.size(), 2000u);  // spread over the table, not piled up
}

TEST(PerVariableTileCoder, AddressesRoundTripAndCoverTheInput) {
  PerVariableTileCoder coder({TileCodingSpec::Layout::PerVariable, 32, {12, 7, 18}, 0});
  EXPECT_EQ(coder.num_active(), 96);
  EXPECT_EQ(coder.num_features(), 32u * (13 + 8 + 19));
  for (FeatureIndex f = 0; f < coder.num_features(); ++f) EXPECT_EQ(coder.feature(coder.address(f)), f);

  Rng rng(9);
  for (int i = 0; i < 200; ++i) {
    std::vector<double> s{rng.uniform(), rng.uniform(), rng.uniform()};
    auto features = coder.active_features(s);
    for (int j = 0; j < 3; ++j) {
      for (int t = 0; t < 32; ++t) {
        const TileAddress a = coder.address(features[j * 32 + t]);
        EXPECT_EQ(a.variable, j);
        EXPECT_EQ(a.tiling, t);
        const auto [low, high] = coder.tile_interval(a);
        EXPECT_LE(low, s[j] + 1e-12);
        EXPECT_GT(high, s[j] - 1e-12);
        EXPECT_NEAR(high - low, 1.0 / coder.spec().tiles[j], 1e-12);
      }
    }
  }
}

TEST(PerVariableTileCoder, TilingsAreDisplacedByEqualFractions) {
  PerVariableTileCoder coder({TileCodingSpec::Layout::PerVariable, 4, {2}, 0});
  for (int t = 0; t < 4; ++t) {
    const auto [low, high] = coder.tile_interval({0, t, 1});
    EXPECT_DOUBLE_EQ(low, (1 - t / 4.0) / 2);
    EXPECT_DOUBLE_EQ(high, (2 - t / 4.0) / 2);
  }
}

TEST(TileCodingSpec, RejectsBadSpecs) {
  EXPECT_THROW(JointTileCoder(joint(0, {8})), InputError);
  EXPECT_THROW(JointTileCoder(joint(8, {})), InputError);
  EXPECT_THROW(JointTileCoder(joint(8, {8, 0})), InputError);
  EXPECT_THROW(PerVariableTileCoder({TileCodingSpec::Layout::PerVariable, 8, {8}, 100}), InputError);
  EXPECT_THROW(parse_layout("diagonal"), InputError);
  PerVariableTileCoder coder({TileCodingSpec::Layout::PerVariable, 2, {3}, 0});
  EXPECT_THROW(coder.feature({0, 2, 0}), InputError);
  EXPECT_THROW(coder.address(static_cast<FeatureIndex>(coder.num_features())), InputError);
}

}  // namespace
}  // namespace game

// The fitness kernel (network_kernel.h) against LibTorch's formulation of the same block, on
// banks that mix architectures and activations, odd tuple counts and empty actions; and the
// threaded fitness_batch against one mapping at a time, bit for bit.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include <torch/torch.h>

#include "fitness/mapped_fitness.h"
#include "fitness/network_kernel.h"
#include "search/genetic_operators.h"
#include "util/errors.h"
#include "util/float_ulps.h"
#include "util/random.h"

namespace game {
namespace {

TaskSpec task(const std::string& name, int variables, int actions) {
  TaskSpec t{name, {}, {}};
  for (int j = 0; j < variables; ++j) t.state_variables.push_back({"v" + std::to_string(j), 0.0, 1.0});
  for (int a = 0; a < actions; ++a) t.actions.push_back("a" + std::to_string(a));
  return t;
}

// Networks (a, j) spread round-robin over groups of different architectures.
TransitionBank mixed_bank(const TaskSpec& target, const std::vector<Architecture>& architectures) {
  const int outputs = target.num_actions() * target.num_state_variables();
  std::vector<BankGroup> groups;
  for (std::size_t g = 0; g < architectures.size(); ++g) {
    std::vector<int> rows;
    for (int k = static_cast<int>(g); k < outputs; k += static_cast<int>(architectures.size())) rows.push_back(k);
    StackedMlp networks(architectures[g], static_cast<std::int64_t>(rows.size()));
    for (std::size_t r = 0; r < rows.size(); ++r) networks.initialize(static_cast<std::int64_t>(r), 100 * g + r);
    groups.push_back({networks, rows});
  }
  return TransitionBank(target, groups);
}

TransitionDataset random_data(const TaskSpec& source, std::size_t n, std::uint64_t seed, int only_actions) {
  TransitionDataset data;
  data.task = source;
  Rng rng(seed);
  std::vector<double> s(static_cast<std::size_t>(source.num_state_variables())), s2(s.size());
  for (std::size_t i = 0; i < n; ++i) {
    for (auto& x : s) x = rng.uniform();
    for (auto& x : s2) x = rng.uniform();
    data.add(s, static_cast<int>(rng.below(static_cast<std::uint64_t>(only_actions))), -1, s2, false);
  }
  return data;
}

void expect_kernel_matches_torch(const TransitionBank& bank, const TransitionDataset& data, int mappings) {
  MappedFitness fitness(bank, data);
  Rng rng(7);
  for (int i = 0; i < mappings; ++i) {
    const IntertaskMapping mapping = random_mapping(fitness.space(), rng);
    for (int a = 0; a < fitness.space().target_actions; ++a)
      for (int b = 0; b < fitness.space().source_actions; ++b) {
        const auto kernel = fitness.block_errors(mapping.state, a, b), reference = fitness.block_errors_torch(mapping.state, a, b);
        const double n = static_cast<double>(fitness.source_tuples(b));
        ASSERT_EQ(kernel.size(), reference.size());
        for (std::size_t j = 0; j < kernel.size(); ++j) {
          if (n == 0) {
            EXPECT_EQ(kernel[j], 0.0);
            continue;
          }
          // MSE to float rounding: what the fitness is made of.
          EXPECT_NEAR(kernel[j] / n, reference[j] / n, 1e-6 + 1e-5 * reference[j] / n) << mapping.id() << " a=" << a << " b=" << b << " j=" << j;
        }
      }
  }
}

// Every compiled target this CPU runs (x86-64, AVX2, AVX-512), not only the one picked.
class EveryTarget : public ::testing::Test {
 protected:
  void TearDown() override { set_kernel_target(best_); }
  template <typename F>
  void on_every_target(F check) {
    for (const std::string& target : kernel_targets()) {
      SCOPED_TRACE(target);
      ASSERT_TRUE(set_kernel_target(target));
      EXPECT_EQ(kernel_target(), target);
      check();
    }
  }
  const std::string best_ = kernel_target();
};

TEST_F(EveryTarget, MatchesTorchOnMixedArchitectures) {
  EXPECT_FALSE(set_kernel_target("no-such-target"));
  const TaskSpec source = task("src", 3, 3), target = task("tgt", 5, 4);
  // 3 source columns: the one-hidden-layer networks take the fused path, the two-layer ones
  // the layered path.
  const TransitionBank bank =
      mixed_bank(target, {{5, {6}, Activation::Tanh}, {5, {4, 3}, Activation::Relu}, {5, {7}, Activation::Logistic}, {5, {3, 5}, Activation::Tanh}});
  on_every_target([&] {
    // 1, a tile's worth and odd counts; the third source action never occurs.
    for (std::size_t n : {1u, 2u, 255u, 256u, 257u, 1001u}) expect_kernel_matches_torch(bank, random_data(source, n, n, 2), 3);
  });
}

// Up to 7 distinct source columns: one-hidden-layer networks on the layered path too.
TEST_F(EveryTarget, ManySourceColumnsTakeTheLayeredPath) {
  const TaskSpec source = task("src", 7, 2), target = task("tgt", 8, 2);
  const TransitionBank bank = mixed_bank(target, {{8, {9}, Activation::Tanh}, {8, {5}, Activation::Relu}});
  on_every_target([&] { expect_kernel_matches_torch(bank, random_data(source, 700, 5, 2), 4); });
}

TEST(FitnessKernel, MatchesTorchWithMoreThan64NetworksAction) {
  // 70 target variables: the kernel's per-call networks come in rounds of 64.
  const TaskSpec source = task("src", 4, 2), target = task("tgt", 70, 2);
  const TransitionBank bank = mixed_bank(target, {{70, {3}, Activation::Tanh}});
  expect_kernel_matches_torch(bank, random_data(source, 300, 3, 2), 1);
}

TEST_F(EveryTarget, ActivationsAreCloseToTheLibraryFunctions) {
  std::vector<float> x;
  for (int i = -2000; i <= 2000; ++i) x.push_back(static_cast<float>(i) / 100.0f);
  x.push_back(1e-5f);
  x.push_back(-3e-4f);
  on_every_target([&] {
    for (Activation act : {Activation::Tanh, Activation::Logistic, Activation::Relu}) {
      std::vector<float> y = x;
      kernel_activate(act, y.data(), static_cast<std::int64_t>(y.size()));
      for (std::size_t i = 0; i < x.size(); ++i) {
        const double v = x[i];
        const double exact = act == Activation::Tanh ? std::tanh(v) : act == Activation::Logistic ? 1 / (1 + std::exp(-v)) : std::max(0.0, v);
        EXPECT_NEAR(y[i], exact, 3e-7) << activation_name(act) << " at " << v;
      }
    }
  });
}

// The error bounds models/simd_math.inc states (bench_fitness --activation-ulps 40 measures them
// over every float), here over every 997th float in [-40, 40] (dense near zero and its
// denormals, as floats are), the worst points that scan found, and the special values: tanh
// within 5 ulp of std::tanh with FMA (6 without: x86-64), logistic within 3e-7 absolute and 3
// ulp where it is at least 0.25; NaN stays NaN, infinities saturate (tanh exactly +-1, logistic
// exactly 1 and within 2e-8 of 0), -0 stays -0.
TEST_F(EveryTarget, TanhIsWithinItsStatedUlpsAndSpecialValuesAreStdTanhs) {
  std::vector<float> x;
  for (std::uint64_t bits = 0; bits <= 0xFFFFFFFFu; bits += 997) {
    float f;
    const auto b = static_cast<std::uint32_t>(bits);
    std::memcpy(&f, &b, sizeof(f));
    if (std::fabs(f) <= 40.0f) x.push_back(f);
  }
  for (float f : {3.9710288f, -3.9710288f, 3.97817087f, 7.93042994f, 3.37064004f, 8.140625f, 9.0f, 1e-40f, -1e-40f}) x.push_back(f);
  const std::vector<float> specials = {INFINITY, -INFINITY, NAN, -0.0f, 0.0f};
  on_every_target([&] {
    const double tanh_ulps = std::string(kernel_target()) == "x86-64" ? 6 : 5;
    std::vector<float> t = x, l = x;
    kernel_activate(Activation::Tanh, t.data(), static_cast<std::int64_t>(t.size()));
    kernel_activate(Activation::Logistic, l.data(), static_cast<std::int64_t>(l.size()));
    double worst_tanh = 0, worst_logistic = 0, worst_logistic_abs = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      worst_tanh = std::max(worst_tanh, ulps_between(t[i], static_cast<float>(std::tanh(static_cast<double>(x[i])))));
      const double logistic = 1 / (1 + std::exp(-static_cast<double>(x[i])));
      worst_logistic_abs = std::max(worst_logistic_abs, std::fabs(l[i] - logistic));
      if (logistic >= 0.25) worst_logistic = std::max(worst_logistic, ulps_between(l[i], static_cast<float>(logistic)));
    }
    EXPECT_LE(worst_tanh, tanh_ulps);
    EXPECT_LE(worst_logistic_abs, 3e-7);
    EXPECT_LE(worst_logistic, 3);
    std::vector<float> s = specials, sl = specials;
    kernel_activate(Activation::Tanh, s.data(), static_cast<std::int64_t>(s.size()));
    kernel_activate(Activation::Logistic, sl.data(), static_cast<std::int64_t>(sl.size()));
    EXPECT_EQ(s[0], 1.0f);
    EXPECT_EQ(s[1], -1.0f);
    EXPECT_TRUE(std::isnan(s[2]));
    EXPECT_TRUE(s[3] == 0.0f && std::signbit(s[3]));
    EXPECT_TRUE(s[4] == 0.0f && !std::signbit(s[4]));
    EXPECT_EQ(sl[0], 1.0f);
    EXPECT_GE(sl[1], 0.0f);  // the final addition fused with the product: 1.4e-8, not 0
    EXPECT_LE(sl[1], 2e-8f);
    EXPECT_TRUE(std::isnan(sl[2]));
    EXPECT_EQ(sl[3], 0.5f);
  });
}

TEST(FitnessKernel, ThreadedBatchIsBitIdenticalToOneMappingAtATime) {
  const TaskSpec source = task("src", 3, 3), target = task("tgt", 4, 5);
  const TransitionBank bank = mixed_bank(target, {{4, {8}, Activation::Tanh}, {4, {5, 4}, Activation::Relu}});
  const TransitionDataset data = random_data(source, 3000, 11, 3);
  MappedFitness sequential(bank, data), threaded(bank, data);
  threaded.set_threads(3);
  EXPECT_EQ(threaded.threads(), 3);
  Rng rng(5);
  for (int generation = 0; generation < 4; ++generation) {
    std::vector<IntertaskMapping> population;
    for (int i = 0; i < 12; ++i) population.push_back(random_mapping(sequential.space(), rng));
    population.push_back(population.front());  // a repeat within the batch
    const std::vector<double> batch = threaded.fitness_batch(population);
    ASSERT_EQ(batch.size(), population.size());
    for (std::size_t i = 0; i < population.size(); ++i) {
      EXPECT_EQ(batch[i], sequential.fitness(population[i])) << population[i].id();
      EXPECT_NEAR(batch[i], sequential.fitness_uncached(population[i]), 1e-12);
    }
    EXPECT_EQ(threaded.blocks_computed(), sequential.blocks_computed());
    EXPECT_EQ(threaded.cache_size(), sequential.cache_size());
  }
  // A bad mapping is refused and leaves the cache usable.
  std::vector<IntertaskMapping> bad{random_mapping(sequential.space(), rng), {{0, 1, 2, 5}, {0, 0, 0, 0, 0}}};
  EXPECT_THROW(threaded.fitness_batch(bad), InputError);
  EXPECT_EQ(threaded.fitness_batch({bad[0], bad[0]})[0], sequential.fitness(bad[0]));
}

}  // namespace
}  // namespace game

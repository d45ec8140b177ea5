#pragma once
// Helpers shared by tests: a scratch folder per test, the message of an expected exception,
// agents from a task's default learning settings, and small synthetic tasks and datasets.

#include <gtest/gtest.h>

#include <unistd.h>

#include <cctype>
#include <exception>
#include <filesystem>
#include <memory>
#include <string>

#include "data/transition_dataset.h"
#include "envs/keepaway/keepaway_config.h"
#include "rl/learning_defaults.h"
#include "rl/sarsa_lambda.h"
#include "util/random.h"

namespace game::testing {

class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() / ("game_" + std::string(info ? info->name() : "test") + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() { std::filesystem::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// The message of the exception of type E that f() throws, or "" when it throws none (so a
// check that the message names something fails then too).
template <class E = std::exception, class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "";
}

// A registered name ("q-value reuse", "keepaway-3v2") as a parameterised test's name: letters,
// digits and underscores.
inline std::string test_name(std::string name) {
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

// A fresh Sarsa(lambda) agent with the task's default tile coding and learning settings.
inline std::unique_ptr<SarsaLambda> agent_from_defaults(const TaskSpec& task, std::uint64_t seed) {
  const auto d = learning_defaults(task);
  return std::make_unique<SarsaLambda>(std::shared_ptr<const TileCoder>(make_tile_coder(d.tile_coding)), task.num_actions(), d.sarsa, seed);
}

// A two-variable, two-action task with bounds [0, 10] and [-1, 1].
inline TaskSpec toy_task() { return {"toy", {{"p", 0.0, 10.0}, {"q", -1.0, 1.0}}, {"Stay", "Push"}}; }

// Linear dynamics in scaled units: p' = 0.9 p + 0.1 q + 0.05 a, q' = 0.5 - 0.3 p + 0.2 q (then
// unscaled), n tuples with uniform states and actions.
inline TransitionDataset linear_dataset(std::size_t n, std::uint64_t seed) {
  TransitionDataset data;
  data.task = toy_task();
  data.seed = seed;
  data.collection = "synthetic";
  Rng rng(seed);
  for (std::size_t i = 0; i < n; ++i) {
    const double p = rng.uniform(), q = rng.uniform();
    const int a = static_cast<int>(rng.below(2));
    const double p2 = 0.9 * p + 0.1 * q + 0.05 * a, q2 = 0.5 - 0.3 * p + 0.2 * q;
    data.add({10 * p, 2 * q - 1}, a, -1.0, {10 * p2, 2 * q2 - 1}, false);
  }
  return data;
}

// A Keepaway task by name with the movement noise off, for constructed positions.
inline keepaway::KeepawayConfig quiet_keepaway(const std::string& name) {
  keepaway::KeepawayConfig config = keepaway::parse_keepaway_name(name);
  config.noise = false;
  return config;
}

}  // namespace game::testing

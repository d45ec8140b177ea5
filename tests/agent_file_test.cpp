#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>

#include "envs/registry.h"
#include "rl/agent_file.h"
#include "rl/episode_runner.h"
#include "rl/learning_defaults.h"
#include "transfer/transferred_values.h"
#include "test_support.h"
#include "util/atomic_file.h"
#include "util/errors.h"

namespace game {
namespace {

class AgentFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    env_ = make_environment("mc2d");
    agent_ = game::testing::agent_from_defaults(env_->spec(), 1);
    train_agent(*env_, *agent_, 3, 9);
    path_ = dir_.file("agent.bin");
    save_agent(path_, *agent_, {env_->spec(), 9, 3});
  }

  std::string bytes() const { return read_file(path_); }
  void write(const std::string& content) const {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out << content;
  }
  std::string load_error() const {
    return game::testing::message_of<IoError>([&] { load_agent(path_); });
  }

  game::testing::ScratchDir dir_;
  std::unique_ptr<Environment> env_;
  std::unique_ptr<SarsaLambda> agent_;
  std::string path_;
};

TEST_F(AgentFileTest, RoundTripsWeightsSettingsAndTask) {
  LoadedAgent loaded = load_agent(path_);
  EXPECT_EQ(loaded.agent->weights(), agent_->weights());
  EXPECT_EQ(loaded.info.task, env_->spec());
  EXPECT_EQ(loaded.info.seed, 9u);
  EXPECT_EQ(loaded.info.episodes_trained, 3);
  EXPECT_TRUE(loaded.agent->coder().spec() == agent_->coder().spec());
  EXPECT_EQ(loaded.agent->settings().alpha, agent_->settings().alpha);
  EXPECT_EQ(loaded.agent->settings().lambda, agent_->settings().lambda);
  bool nonzero = false;
  for (double w : loaded.agent->weights()) nonzero |= w != 0.0;
  EXPECT_TRUE(nonzero);
  // No temporary files left beside it.
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir_.path())) files += entry.is_regular_file();
  EXPECT_EQ(files, 1);
}

TEST_F(AgentFileTest, RefusesTruncatedFiles) {
  const std::string full = bytes();
  for (std::size_t keep : {std::size_t{0}, std::size_t{5}, std::size_t{20}, full.size() / 2, full.size() - 1}) {
    write(full.substr(0, keep));
    const std::string error = load_error();
    EXPECT_NE(error.find(path_), std::string::npos) << error;
    EXPECT_TRUE(error.find("truncated") != std::string::npos || error.find("not a GAME agent") != std::string::npos) << error;
  }
}

TEST_F(AgentFileTest, RefusesCorruptFiles) {
  std::string data = bytes();
  data[data.size() / 2] ^= 0x5a;
  write(data);
  EXPECT_NE(load_error().find("checksum"), std::string::npos);
}

TEST_F(AgentFileTest, RefusesOtherFilesAndVersions) {
  std::string data = bytes();
  write("a plain text file, nothing like an agent");
  EXPECT_NE(load_error().find("not a GAME agent file"), std::string::npos);
  data[8] = 9;  // version 9
  write(data);
  EXPECT_NE(load_error().find("version 9"), std::string::npos);
  std::filesystem::remove(path_);
  EXPECT_NE(load_error().find("cannot open"), std::string::npos);
}

// A Q-value must be a number: an agent whose weights diverged (or a transfer overflowed) is not
// saved, and a file carrying a NaN or an infinity (which a transfer would copy into every
// target agent) is refused naming the weight.
TEST_F(AgentFileTest, NonFiniteWeightsAreNeitherSavedNorLoaded) {
  for (const double bad : {std::nan(""), HUGE_VAL}) {
    agent_->mutable_weights()[17] = bad;
    const std::string refused = game::testing::message_of<InputError>([&] { save_agent(dir_.file("bad.bin"), *agent_, {env_->spec(), 9, 3}); });
    EXPECT_NE(refused.find("bad.bin: not saved: weight 17 of set 0 is "), std::string::npos) << refused;
    EXPECT_FALSE(std::filesystem::exists(dir_.file("bad.bin")));
    // The same file as another program could write it: the weight's bytes replaced, the
    // checksum made right again.
    agent_->mutable_weights()[17] = 1234.5;
    save_agent(path_, *agent_, {env_->spec(), 9, 3});
    std::string data = bytes();
    const double marker = 1234.5;
    const std::size_t at = data.find(std::string(reinterpret_cast<const char*>(&marker), sizeof(marker)));
    ASSERT_NE(at, std::string::npos);
    std::memcpy(data.data() + at, &bad, sizeof(bad));
    const std::uint64_t checksum = agent_file_checksum(data.data(), data.size() - sizeof(std::uint64_t));
    std::memcpy(data.data() + data.size() - sizeof(checksum), &checksum, sizeof(checksum));
    write(data);
    const std::string error = load_error();
    EXPECT_NE(error.find(path_ + ": weight 17 of set 0 is "), std::string::npos) << error;
    EXPECT_NE(error.find("(a Q-value must be finite)"), std::string::npos) << error;
  }
}

// The values a transfer carries are bounded before any search judges them: a weight scale that
// is not a finite number >= 0, or one that makes the largest weight overflow, is refused (it
// ended a search with a raw JSON error over a NaN score), and so is a scale given to a method
// that has none.
TEST_F(AgentFileTest, TransferredValuesRefuseAScaleThatOverflows) {
  auto loaded = std::make_shared<const LoadedAgent>(load_agent(path_));
  const TaskSpec mc3d = task_spec("mc3d");
  EXPECT_NO_THROW(TransferredValues(loaded, mc3d, "cmac weights", {{"weight_scale", 2.0}}));
  const auto refusal = [&](const char* method, double scale) {
    return game::testing::message_of<InputError>([&] { TransferredValues(loaded, mc3d, method, {{"weight_scale", scale}}); });
  };
  EXPECT_NE(refusal("cmac weights", 1e300).find("transferred values: source weights up to"), std::string::npos) << refusal("cmac weights", 1e300);
  for (const double scale : {std::nan(""), -1.0})
    EXPECT_NE(refusal("cmac weights", scale).find("cmac weights settings: 'weight_scale' must be a number in [0, "), std::string::npos)
        << scale << ": " << refusal("cmac weights", scale);
  EXPECT_NE(refusal("q-value reuse", 2.0).find("q-value reuse settings: unknown key 'weight_scale'"), std::string::npos) << refusal("q-value reuse", 2.0);
}

// A name of up to 255 bytes (the file system's limit) is written, its temporary shortening its
// own base name (one of 236-255 bytes used to fail after the work); a longer one is refused
// before any work, naming the limit.
TEST(AtomicFile, NamesUpToTheFileSystemsLimitAreWrittenAndLongerOnesRefused) {
  game::testing::ScratchDir dir;
  for (const std::size_t length : {std::size_t{236}, std::size_t{250}, std::size_t{255}}) {
    const std::string path = dir.file(std::string(length - 5, 'n') + ".json");
    write_file_atomically(path, std::string("{}"));
    EXPECT_EQ(read_file(path), "{}") << length;
  }
  const std::string too_long = dir.file(std::string(256, 'n'));
  const std::string error = game::testing::message_of<IoError>([&] { check_output_file(too_long); });
  EXPECT_NE(error.find("a file name of 256 bytes, more than the 255 a file system takes"), std::string::npos) << error;
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) files += entry.is_regular_file();
  EXPECT_EQ(files, 3);  // no temporary left
}

TEST(AtomicFile, FailedWriteLeavesTheOldFileAndNoTemporary) {
  const auto dir = std::filesystem::temp_directory_path() / ("game_atomic_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "result.json").string();
  write_file_atomically(path, std::string("old"));
  EXPECT_THROW(write_file_atomically(path,
                                     [](std::ostream& out) {
                                       out << "half";
                                       throw InputError("bad value");
                                     }),
               InputError);
  EXPECT_EQ(read_file(path), "old");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) files += entry.is_regular_file();
  EXPECT_EQ(files, 1);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace game

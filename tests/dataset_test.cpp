#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <tuple>

#include <nlohmann/json.hpp>

#include <torch/serialize.h>
#include <torch/torch.h>

#include "data/collect.h"
#include "data/dataset_bytes.h"
#include "data/dataset_file.h"
#include "data/dataset_tensors.h"
#include "data/split.h"
#include "envs/registry.h"
#include "rl/learning_defaults.h"
#include "test_support.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/zip_structure.h"

namespace game {
namespace {

using testing::ScratchDir;

TEST(Collect, RandomTuplesFollowTheEnvironment) {
  auto env = make_environment("mc3d", {200});
  const TransitionDataset data = collect_random(*env, 3, 5);
  ASSERT_EQ(data.size(), 600u);  // random actions never reach the goal in 200 steps
  EXPECT_EQ(data.task, env->spec());
  EXPECT_EQ(data.collection, "random");
  for (std::size_t i = 0; i + 1 < data.size(); ++i) {
    if (i % 200 == 199) continue;  // episode boundary
    for (int j = 0; j < 4; ++j) EXPECT_EQ(data.next_state(i, j), data.state(i + 1, j));
  }
  // Replaying the recorded actions from the recorded start reproduces the next states.
  env->reset_to({data.state(0, 0), data.state(0, 1), data.state(0, 2), data.state(0, 3)});
  StepResult r = env->step(static_cast<int>(data.actions[0]));
  for (int j = 0; j < 4; ++j) EXPECT_NEAR(r.observation[static_cast<std::size_t>(j)], data.next_state(0, j), 1e-6);
  const auto counts = data.action_counts();
  for (long c : counts) EXPECT_NEAR(c, 120, 40);
  EXPECT_EQ(collect_random(*env, 3, 5).states, data.states);
}

void expect_same_rows(const TransitionDataset& a, const TransitionDataset& b) {
  EXPECT_EQ(a.task, b.task);
  EXPECT_EQ(std::tie(a.seed, a.collection, a.episodes, a.transition), std::tie(b.seed, b.collection, b.episodes, b.transition));
  EXPECT_EQ(a.states, b.states);
  EXPECT_EQ(a.actions, b.actions);
  EXPECT_EQ(a.rewards, b.rewards);
  EXPECT_EQ(a.next_states, b.next_states);
  EXPECT_EQ(a.terminated, b.terminated);
  EXPECT_EQ(a.durations, b.durations);
}

// A random exploration's episodes are independent work (each draws its own actions): collected
// in parts of any size, on any process, and joined in order, they give the rows of one run,
// which is what lets the pipeline spread D_target over the ranks.
TEST(Collect, AnExplorationInPartsGivesTheRowsOfOneRun) {
  for (const auto& [task, transition] : {std::pair<std::string, TransitionKind>{"mc3d", TransitionKind::Decision},
                                         {"keepaway-3v2", TransitionKind::Decision},
                                         {"keepaway-4v3-full", TransitionKind::Cycle}}) {
    SCOPED_TRACE(task);
    const CollectionPlan plan{7, 0.0, 11, transition, "random"};
    auto process = make_decision_process(task, {300});
    RandomDecisions random(process->spec().num_actions(), plan.seed);
    const TransitionDataset whole = collect(*process, random, plan);
    ASSERT_GT(whole.size(), 7u);
    for (long per_part : {1L, 3L, 7L, 50L}) {
      SCOPED_TRACE(per_part);
      std::vector<TransitionDataset> parts;
      for (long k = 0; k < exploration_parts(plan, per_part); ++k) {
        auto own = make_decision_process(task, {300});  // a part runs on its own copy of the task, as on another rank
        parts.push_back(rows_from_bytes(rows_to_bytes(collect_part(*own, plan, per_part, k)), dataset_of(own->spec(), plan)));
      }
      EXPECT_EQ(static_cast<long>(parts.size()), (7 + per_part - 1) / per_part);
      expect_same_rows(join_parts(parts), whole);
    }
  }
  // Each episode's actions are its own: episode 1 alone is not episode 0's actions again.
  auto process = make_decision_process("mc3d", {300});
  const CollectionPlan plan{2, 0.0, 11, TransitionKind::Decision, "random"};
  const TransitionDataset first = collect_part(*process, plan, 1, 0), second = collect_part(*process, plan, 1, 1);
  EXPECT_NE(first.actions, second.actions);
}

TEST(Collect, TrainingWhileRecordingLearns) {
  auto env = make_environment("mc2d");
  auto d = learning_defaults(env->spec());
  SarsaLambda agent(std::shared_ptr<const TileCoder>(make_tile_coder(d.tile_coding)), 3, d.sarsa, 1);
  const TransitionDataset data = collect_with_agent(*env, agent, 30, 2);
  EXPECT_EQ(data.collection, "train");
  long terminal = 0;
  for (auto t : data.terminated) terminal += t;
  EXPECT_EQ(terminal, 30);  // every episode reached the goal
  bool learned = false;
  for (double w : agent.weights()) learned |= w != 0;
  EXPECT_TRUE(learned);
}

TEST(DatasetFile, RoundTripsExactly) {
  ScratchDir dir;
  auto env = make_environment("mc3d", {300});
  const TransitionDataset data = collect_random(*env, 2, 9);
  save_dataset(dir.file("d.pt"), data);
  const TransitionDataset back = load_dataset(dir.file("d.pt"));
  expect_same_rows(back, data);
  EXPECT_EQ(back.seed, 9u);
  EXPECT_EQ(back.episodes, 2);
}

TEST(DatasetTensors, ScaleByTheTaskBounds) {
  const TransitionDataset data = testing::linear_dataset(50, 3);
  const ScaledTransitions t = scaled_transitions(data);
  ASSERT_EQ(t.states.sizes(), (std::vector<std::int64_t>{50, 2}));
  for (std::int64_t i = 0; i < 50; ++i) {
    EXPECT_NEAR(t.states[i][0].item<float>(), data.state(static_cast<std::size_t>(i), 0) / 10.0, 1e-6);
    EXPECT_NEAR(t.next_states[i][1].item<float>(), (data.next_state(static_cast<std::size_t>(i), 1) + 1) / 2.0, 1e-6);
  }
}

class BadDatasetFile : public ::testing::Test {
 protected:
  void SetUp() override {
    data_ = testing::linear_dataset(10, 1);
    save_dataset(dir_.file("good.pt"), data_);
  }
  // Rewrites the good file's dict with one field changed, and returns the loader's message.
  std::string error_after(const std::function<void(c10::impl::GenericDict&)>& change) {
    const std::string bytes = read_file(dir_.file("good.pt"));
    auto dict = torch::pickle_load(std::vector<char>(bytes.begin(), bytes.end())).toGenericDict();
    change(dict);
    const auto out = torch::pickle_save(c10::IValue(dict));
    write_file_atomically(dir_.file("bad.pt"), std::string(out.begin(), out.end()), true);
    return testing::message_of<IoError>([&] { load_dataset(dir_.file("bad.pt")); });
  }
  ScratchDir dir_;
  TransitionDataset data_;
};

TEST_F(BadDatasetFile, AShortFieldIsNamedWithEveryFieldsLength) {
  const std::string message =
      error_after([](auto& dict) { dict.insert_or_assign("actions", dict.at("actions").toTensor().slice(0, 0, 9).clone()); });
  EXPECT_NE(message.find("the fields disagree on the number of tuples (states 10, actions 9, rewards 10"), std::string::npos) << message;
}

TEST_F(BadDatasetFile, NamesTheFileAndField) {
  std::string e = error_after([](auto& d) { (void)d.erase("rewards"); });
  EXPECT_NE(e.find("bad.pt: missing field 'rewards'"), std::string::npos) << e;
  e = error_after([](auto& d) { d.insert_or_assign("states", torch::zeros({10, 3})); });
  EXPECT_NE(e.find("'states' has shape [10, 3], expected [10, 2]"), std::string::npos) << e;
  e = error_after([](auto& d) { d.insert_or_assign("actions", torch::zeros({10}, torch::kInt32)); });
  EXPECT_NE(e.find("'actions' has dtype Int, expected Long"), std::string::npos) << e;
  e = error_after([](auto& d) { d.insert_or_assign("next_states", torch::zeros({10, 2}, torch::kFloat64)); });
  EXPECT_NE(e.find("'next_states' has dtype Double"), std::string::npos) << e;
  e = error_after([](auto& d) {
    auto s = d.at("states").toTensor().clone();
    s[4][1] = std::nanf("");
    d.insert_or_assign("states", s);
  });
  EXPECT_NE(e.find("states[4] q is nan (refused"), std::string::npos) << e;
  e = error_after([](auto& d) {
    auto s = d.at("next_states").toTensor().clone();
    s[2][0] = INFINITY;
    d.insert_or_assign("next_states", s);
  });
  EXPECT_NE(e.find("next_states[2] p is inf"), std::string::npos) << e;
  e = error_after([](auto& d) {
    auto s = d.at("states").toTensor().clone();
    s[5][0] = 25;  // p's bounds are [0, 10]
    d.insert_or_assign("states", s);
  });
  EXPECT_NE(e.find("states[5] p is 25, far outside the task's bounds [0, 10]"), std::string::npos) << e;
  e = error_after([](auto& d) {
    auto a = d.at("actions").toTensor().clone();
    a[3] = 7;
    d.insert_or_assign("actions", a);
  });
  EXPECT_NE(e.find("actions[3] = 7 is out of range 0..1"), std::string::npos) << e;
  e = error_after([](auto& d) { d.insert_or_assign("meta", std::string("{\"format\": \"game.transitions\", \"version\": 3}")); });
  EXPECT_NE(e.find("meta.version 3 is not supported (this build reads 1 to 2)"), std::string::npos) << e;
  e = error_after([](auto& d) { (void)d.erase("durations"); });
  EXPECT_NE(e.find("bad.pt: missing field 'durations'"), std::string::npos) << e;
}

// A pickled tensor is a view whose offset and strides the file states: one reaching past the
// bytes of its storage is refused (data info used to copy past them), edited here in the
// pickle itself as a hostile file would be (offset 0 -> 5, row stride 2 -> 3 of 'states').
TEST_F(BadDatasetFile, RefusesTensorsReachingPastTheirStorage) {
  const std::string bytes = read_file(dir_.file("good.pt"));
  const std::string states_view = std::string("K\x00(K\nK\x02t(K\x02K\x01t", 14);  // offset 0, sizes (10, 2), strides (2, 1)
  const std::size_t at = bytes.find(states_view);
  ASSERT_NE(at, std::string::npos) << "the pickle's layout changed; find the states view again";
  for (const auto& [position, value] : {std::pair<std::size_t, char>{1, 5}, {10, 3}}) {
    std::string edited = bytes;
    edited[at + position] = value;
    write_file_atomically(dir_.file("view.pt"), edited, true);
    const std::string e = testing::message_of<IoError>([&] { load_dataset(dir_.file("view.pt")); });
    EXPECT_NE(e.find("view.pt: field 'states' reaches byte"), std::string::npos) << e;
    EXPECT_NE(e.find("of a storage of 80 bytes (edited or truncated)"), std::string::npos) << e;
  }
}

// Sizes the pickle declares are checked before the unpickler allocates them: a string declared
// 2 GB long in a 3 KB file (the fuzzer's out-of-memory), and a tensor whose storage record is
// read as a wider type than its bytes hold (a fuzz finding: int64 actions over a float record
// of half their size, read past by data info).
TEST_F(BadDatasetFile, RefusesDeclaredSizesBeyondWhatTheFileHolds) {
  const std::string bytes = read_file(dir_.file("good.pt"));
  const std::string name = std::string("X\x07\x00\x00\x00" "actions", 12);
  const std::size_t at = bytes.find(name);
  ASSERT_NE(at, std::string::npos);
  std::string long_string = bytes;
  long_string.replace(at + 1, 4, std::string("\xff\xff\xff\x7f", 4));
  write_file_atomically(dir_.file("long.pt"), long_string, true);
  std::string e = testing::message_of<IoError>([&] { load_dataset(dir_.file("long.pt")); });
  EXPECT_NE(e.find("long.pt: not a dataset's pickle (byte "), std::string::npos) << e;
  EXPECT_NE(e.find(" declares 2147483647 bytes, more than the "), std::string::npos) << e;
  // actions' storage record swapped for rewards' (floats: 4 bytes each, not 8)
  const std::size_t actions_storage = bytes.find("LongStorage");
  ASSERT_NE(actions_storage, std::string::npos);
  const std::size_t key = bytes.find(std::string("X\x01\x00\x00\x00" "1", 6), actions_storage);
  ASSERT_NE(key, std::string::npos);
  std::string swapped = bytes;
  swapped[key + 5] = '2';
  write_file_atomically(dir_.file("swapped.pt"), swapped, true);
  e = testing::message_of<IoError>([&] { load_dataset(dir_.file("swapped.pt")); });
  EXPECT_NE(e.find("swapped.pt: field 'actions' reaches byte 80 of a storage of 40 bytes"), std::string::npos) << e;
}

// LibTorch's unpickler trusts the pickle's stack and memo: a TUPLE3 where two values lie above
// the last mark freed memory it never allocated (CI's fuzz finding), a LONG_BINPUT of a huge id
// padded the memo to gigabytes. Each is refused, naming the file and the opcode's byte.
TEST_F(BadDatasetFile, RefusesPicklesWhoseStackOrMemoLibTorchWouldOverrun) {
  const std::string bytes = read_file(dir_.file("good.pt"));
  // The pickle ends with the meta string, SETITEMS into the dict, BINPUT of the dict, STOP.
  const std::size_t end = bytes.find("uq", bytes.find("\"version\":"));
  const std::size_t start = bytes.find(std::string("\x80\x02}(", 4));  // PROTO 2, the dict, the MARK of its items
  const std::size_t first_put = bytes.find(std::string("statesq\x00", 8), start);  // the first key, memoised
  ASSERT_NE(end, std::string::npos) << "the pickle's layout changed; find its end again";
  ASSERT_NE(start, std::string::npos) << "the pickle's layout changed; find its start again";
  ASSERT_NE(first_put, std::string::npos) << "the pickle's layout changed; find its first BINPUT again";
  auto refusal = [&](std::size_t at, char opcode) {
    std::string edited = bytes;
    edited[at] = opcode;
    write_file_atomically(dir_.file("stack.pt"), edited, true);
    return testing::message_of<IoError>([&] { load_dataset(dir_.file("stack.pt")); });
  };
  const std::string tuple3 = refusal(end + 1, '\x87');  // BINPUT -> TUPLE3 with only the dict on the stack
  EXPECT_NE(tuple3.find("stack.pt: not a dataset's pickle (opcode 0x87 at byte "), std::string::npos) << tuple3;
  EXPECT_NE(tuple3.find(" takes 3 values; the stack holds 1 above its last mark)"), std::string::npos) << tuple3;
  const std::string memo = refusal(first_put + 7, '\x07');
  EXPECT_NE(memo.find("memoises at id 7 where the memo holds 0)"), std::string::npos) << memo;
  const std::string mark = refusal(start + 3, 't');  // MARK -> TUPLE: SETITEMS later finds no mark
  EXPECT_NE(mark.find("opcode 0x74 at byte "), std::string::npos) << mark;
  EXPECT_NE(mark.find(" closes a mark that was never made)"), std::string::npos) << mark;
}

// The task a file describes is one a learner can use, and the registered one where it names one.
TEST_F(BadDatasetFile, RefusesTasksThatCannotBeOrAreNotTheOnesTheyName) {
  auto with_meta = [&](const std::function<void(nlohmann::json&)>& edit) {
    return error_after([&](auto& d) {
      nlohmann::json meta = nlohmann::json::parse(d.at("meta").toStringRef());
      edit(meta);
      d.insert_or_assign("meta", meta.dump());
    });
  };
  std::string e = with_meta([](nlohmann::json& m) { m["state_variables"][0]["low"] = 20.0; });  // p: [20, 10]
  EXPECT_NE(e.find("variable 'p' has bounds [20, 10], which need finite low < high"), std::string::npos) << e;
  e = with_meta([](nlohmann::json& m) { m["env"] = "mc3d"; });  // mc3d's name on the toy task's variables
  EXPECT_NE(e.find("it names task 'mc3d' but is not that task (2 state variables vs 4"), std::string::npos) << e;
  e = with_meta([](nlohmann::json& m) { m["env"] = ""; });
  EXPECT_NE(e.find("the task has no name"), std::string::npos) << e;
  e = with_meta([](nlohmann::json& m) { m.erase("env"); });
  EXPECT_NE(e.find("bad.pt: meta.env does not name a task"), std::string::npos) << e;
  e = with_meta([](nlohmann::json& m) { m["state_variables"][1]["name"] = "p"; });
  EXPECT_NE(e.find("two state variables are named 'p'"), std::string::npos) << e;
  // Integers are integers (1e300 episodes read as -9.2e18, a seed of -1 as 2^64 - 1, version 2.7
  // as 2), and a transition is one of the two kinds.
  for (const auto& [key, value, needle] : std::vector<std::tuple<std::string, nlohmann::json, std::string>>{
           {"episodes", 1e300, "meta.episodes must be an integer in [0, "},
           {"seed", -1, "meta.seed must be an integer in [0, "},
           {"seed", 1.5, "meta.seed must be an integer"},
           {"version", 2.7, "meta.version must be an integer"},
           {"transition", "weird", "meta.transition must be \"decision\" or \"cycle\", got 'weird'"}}) {
    e = with_meta([&](nlohmann::json& m) { m[key] = value; });
    EXPECT_NE(e.find(needle), std::string::npos) << key << ": " << e;
  }
  e = error_after([](auto& d) { d.insert_or_assign("durations", torch::full({10}, std::int64_t{1} << 62, torch::kInt64)); });
  EXPECT_NE(e.find("durations[0] = 4611686018427387904 (refused: a transition lasts 1 to 1000000000 steps)"), std::string::npos) << e;
}

TEST_F(BadDatasetFile, RefusesTruncatedAndForeignFiles) {
  const std::string bytes = read_file(dir_.file("good.pt"));
  write_file_atomically(dir_.file("cut.pt"), bytes.substr(0, bytes.size() / 2), true);
  EXPECT_THROW(load_dataset(dir_.file("cut.pt")), IoError);
  write_file_atomically(dir_.file("text.pt"), std::string("hello"), true);
  EXPECT_THROW(load_dataset(dir_.file("text.pt")), IoError);
  EXPECT_THROW(load_dataset(dir_.file("missing.pt")), IoError);
}

// The archive is checked before LibTorch's zip reader sees it (util/zip_structure.h): an end
// record or directory that points outside the file is refused naming it, not read past.
TEST_F(BadDatasetFile, RefusesArchivesWhoseDirectoryPointsOutsideTheFile) {
  const std::string bytes = read_file(dir_.file("good.pt"));
  const std::size_t end = bytes.rfind(std::string("PK\x05\x06", 4));
  ASSERT_NE(end, std::string::npos);
  auto refused = [&](std::string edited, const std::string& needle) {
    write_file_atomically(dir_.file("edited.pt"), edited, true);
    const std::string e = testing::message_of<IoError>([&] { load_dataset(dir_.file("edited.pt")); });
    EXPECT_NE(e.find("edited.pt: not a well-formed torch archive (" + needle), std::string::npos) << e;
  };
  refused(bytes.substr(0, end), "no zip end record");
  std::string far = bytes;
  const std::size_t zip64_locator = end - 20;
  const std::uint64_t past_end = bytes.size() + 100;
  std::memcpy(far.data() + zip64_locator + 8, &past_end, sizeof(past_end));
  refused(far, "a zip64 locator that points at no zip64 end record");
  // The (zip64) end record's directory offset, then its size, pointing past the file.
  std::uint64_t zip64_end = 0;
  std::memcpy(&zip64_end, bytes.data() + zip64_locator + 8, sizeof(zip64_end));
  for (const std::size_t field : {std::size_t{48}, std::size_t{40}}) {  // offset, size
    std::string outside = bytes;
    std::memcpy(outside.data() + zip64_end + field, &past_end, sizeof(past_end));
    refused(outside, "a central directory outside the file");
  }
  std::string entry = bytes;
  const std::size_t first = bytes.find(std::string("PK\x01\x02", 4));
  const std::uint32_t nowhere = static_cast<std::uint32_t>(first - 3);  // inside the last entry's data
  std::memcpy(entry.data() + first + 42, &nowhere, sizeof(nowhere));
  refused(entry, "the entry at byte");
  check_zip_structure(bytes, "good.pt");  // the file LibTorch wrote passes
}

TEST(Split, DisjointCoveringStratifiedAndSeeded) {
  const TransitionDataset data = testing::linear_dataset(1000, 4);
  const ActionSplit split = split_by_action(data, 0.2, 5, 11);
  std::vector<int> seen(data.size(), 0);
  for (int a = 0; a < 2; ++a) {
    const auto n = static_cast<double>(data.action_counts()[static_cast<std::size_t>(a)]);
    EXPECT_NEAR(static_cast<double>(split.test[a].size()), 0.2 * n, 1.0);
    for (auto row : split.test[a]) {
      EXPECT_EQ(data.actions[static_cast<std::size_t>(row)], a);
      ++seen[static_cast<std::size_t>(row)];
    }
    std::vector<int> in_fold(data.size(), 0);
    std::size_t fold_total = 0;
    for (int f = 0; f < 5; ++f) {
      const auto& fold = split.folds[a][f];
      EXPECT_NEAR(static_cast<double>(fold.size()), static_cast<double>(split.train[a].size()) / 5, 1.0);
      fold_total += fold.size();
      for (auto row : fold) ++in_fold[static_cast<std::size_t>(row)];
      EXPECT_EQ(split.fold_training_rows(a, f).size() + fold.size(), split.train[a].size());
    }
    EXPECT_EQ(fold_total, split.train[a].size());
    for (auto row : split.train[a]) {
      EXPECT_EQ(in_fold[static_cast<std::size_t>(row)], 1);
      ++seen[static_cast<std::size_t>(row)];
    }
  }
  for (int s : seen) EXPECT_EQ(s, 1);
  const ActionSplit again = split_by_action(data, 0.2, 5, 11), other = split_by_action(data, 0.2, 5, 12);
  EXPECT_EQ(again.test, split.test);
  EXPECT_EQ(again.folds, split.folds);
  EXPECT_NE(other.test, split.test);
}

TEST(Split, SubsamplesAndRefusesTooFewTuples) {
  const TransitionDataset data = testing::linear_dataset(1000, 4);
  const ActionSplit capped = split_by_action(data, 0.2, 5, 1, 100);
  EXPECT_EQ(capped.train[0].size() + capped.test[0].size(), 100u);
  TransitionDataset tiny = testing::linear_dataset(1000, 4);
  for (auto& a : tiny.actions) a = 0;  // no tuples for Push
  const std::string no_push = testing::message_of<InputError>([&] { split_by_action(tiny, 0.2, 5, 1); });
  EXPECT_NE(no_push.find("action 'Push' has 0 tuples"), std::string::npos) << no_push;
  EXPECT_THROW(split_by_action(data, 1.0, 5, 1), InputError);
  EXPECT_THROW(split_by_action(data, 0.2, 1, 1), InputError);
}

}  // namespace
}  // namespace game

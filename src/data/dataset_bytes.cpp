#include "data/dataset_bytes.h"

#include <cstdint>
#include <cstring>

#include <fmt/format.h>

#include "util/errors.h"

namespace game {

namespace {

template <typename T>
void put(std::string& out, const std::vector<T>& values) {
  out.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
}

// Reads `count` values of T at `at`, moving it on.
template <typename T>
void take(const std::string& bytes, std::size_t& at, std::size_t count, std::vector<T>& into) {
  if (count > (bytes.size() - at) / sizeof(T)) throw ProgrammingError(fmt::format("dataset rows: {} bytes end before their values", bytes.size()));
  into.resize(count);
  std::memcpy(into.data(), bytes.data() + at, count * sizeof(T));
  at += count * sizeof(T);
}

}  // namespace

std::string rows_to_bytes(const TransitionDataset& data) {
  std::string out;
  put(out, std::vector<std::int64_t>{static_cast<std::int64_t>(data.episodes), static_cast<std::int64_t>(data.size())});
  put(out, data.states);
  put(out, data.actions);
  put(out, data.rewards);
  put(out, data.next_states);
  put(out, data.terminated);
  put(out, data.durations);
  return out;
}

TransitionDataset rows_from_bytes(const std::string& bytes, const TransitionDataset& metadata) {
  TransitionDataset data;
  data.task = metadata.task;
  data.seed = metadata.seed;
  data.collection = metadata.collection;
  data.transition = metadata.transition;
  std::size_t at = 0;
  std::vector<std::int64_t> head;
  take(bytes, at, 2, head);
  if (head[0] < 0 || head[1] < 0) throw ProgrammingError("dataset rows: a negative count");
  data.episodes = static_cast<long>(head[0]);
  const auto rows = static_cast<std::size_t>(head[1]), m = static_cast<std::size_t>(data.num_state_variables());
  take(bytes, at, rows * m, data.states);
  take(bytes, at, rows, data.actions);
  take(bytes, at, rows, data.rewards);
  take(bytes, at, rows * m, data.next_states);
  take(bytes, at, rows, data.terminated);
  take(bytes, at, rows, data.durations);
  if (at != bytes.size()) throw ProgrammingError(fmt::format("dataset rows: {} bytes past the rows", bytes.size() - at));
  return data;
}

}  // namespace game

#include "rl/agent_file.h"

#include <cmath>
#include <cstring>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "rl/task_json.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/json_text.h"
#include "util/json_integer.h"
#include "util/random.h"

namespace game {

namespace {

constexpr char kMagic[8] = {'G', 'A', 'M', 'E', 'A', 'G', 'N', 'T'};

// The last 8 bytes hold the FNV-1a checksum of everything before them.
bool checksum_matches(const std::string& bytes) {
  std::uint64_t stored = 0;
  if (bytes.size() < sizeof(stored)) return false;
  const std::size_t body = bytes.size() - sizeof(stored);
  std::memcpy(&stored, bytes.data() + body, sizeof(stored));
  return stored == agent_file_checksum(bytes.data(), body);
}

template <typename T>
void put(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

// Reads fixed-size fields from a byte buffer, failing with the file's name on truncation.
class Reader {
 public:
  Reader(const std::string& path, const std::string& bytes) : path_(path), bytes_(bytes) {}
  template <typename T>
  T get(const char* what) {
    need(sizeof(T), what);
    T value;
    std::memcpy(&value, bytes_.data() + offset_, sizeof(T));
    offset_ += sizeof(T);
    return value;
  }
  std::string take(std::size_t size, const char* what) {
    need(size, what);
    std::string out = bytes_.substr(offset_, size);
    offset_ += size;
    return out;
  }
  std::size_t offset() const { return offset_; }
  std::size_t remaining() const { return bytes_.size() - offset_; }

 private:
  void need(std::size_t size, const char* what) const {
    if (bytes_.size() - offset_ < size) throw IoError(fmt::format("{}: truncated agent file (ends inside the {})", path_, what));
  }
  const std::string& path_;
  const std::string& bytes_;
  std::size_t offset_ = 0;
};

}  // namespace

std::uint64_t agent_file_checksum(const char* data, std::size_t size) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;  // FNV-1a 64
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= static_cast<unsigned char>(data[i]);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

std::vector<const SarsaLambda*> LoadedAgent::weight_sets() const {
  std::vector<const SarsaLambda*> sets{agent.get()};
  for (const auto& other : others) sets.push_back(other.get());
  return sets;
}

std::vector<std::unique_ptr<SarsaLambda>> LoadedAgent::release_weight_sets() {
  std::vector<std::unique_ptr<SarsaLambda>> sets;
  sets.push_back(std::move(agent));
  for (auto& other : others) sets.push_back(std::move(other));
  others.clear();
  return sets;
}

void save_agent(const std::string& path, const SarsaLambda& agent, const AgentInfo& info) { save_agents(path, {&agent}, info); }

void save_agents(const std::string& path, const std::vector<const SarsaLambda*>& agents, const AgentInfo& info) {
  if (agents.empty()) throw InputError(fmt::format("{}: no agent to save", path));
  const SarsaLambda& agent = *agents.front();
  for (const SarsaLambda* other : agents)
    if (!(other->coder().spec() == agent.coder().spec()) || other->weights().size() != agent.weights().size())
      throw InputError(fmt::format("{}: the agents to save differ in tile coding", path));
  // What the loader would refuse is not written: a diverged learner or an overflowing transfer.
  for (std::size_t k = 0; k < agents.size(); ++k) {
    const std::vector<double>& weights = agents[k]->weights();
    for (std::size_t i = 0; i < weights.size(); ++i)
      if (!std::isfinite(weights[i]))
        throw InputError(fmt::format("{}: not saved: weight {} of set {} is {} (learning diverged, or a transfer overflowed: lower alpha or "
                                     "the weight scale)",
                                     path, i, k, weights[i]));
  }
  const TileCodingSpec& coding = agent.coder().spec();
  const SarsaSettings& s = agent.settings();
  const nlohmann::json header = {
      {"task", task_to_json(info.task)},
      {"tile_coding",
       {{"layout", layout_name(coding.layout)}, {"tilings", coding.tilings}, {"tiles", coding.tiles}, {"table_size", coding.table_size}}},
      {"sarsa", {{"alpha", s.alpha}, {"lambda", s.lambda}, {"gamma", s.gamma}, {"epsilon", s.epsilon}, {"trace_cutoff", s.trace_cutoff}}},
      {"seed", info.seed},
      {"episodes_trained", info.episodes_trained},
      {"weight_sets", agents.size()}};
  const std::string header_text = header.dump();

  std::string bytes(kMagic, sizeof(kMagic));
  put<std::uint32_t>(bytes, kAgentFormatVersion);
  put<std::uint64_t>(bytes, header_text.size());
  bytes += header_text;
  for (const SarsaLambda* a : agents) {
    put<std::uint64_t>(bytes, a->weights().size());
    bytes.append(reinterpret_cast<const char*>(a->weights().data()), a->weights().size() * sizeof(double));
  }
  put<std::uint64_t>(bytes, agent_file_checksum(bytes.data(), bytes.size()));
  write_file_atomically(path, bytes, /*binary=*/true);
}

LoadedAgent load_agent(const std::string& path, std::uint64_t seed) {
  const std::string bytes = read_file(path);
  Reader in(path, bytes);
  if (in.take(sizeof(kMagic), "magic") != std::string(kMagic, sizeof(kMagic)))
    throw IoError(fmt::format("{}: not a GAME agent file (bad magic)", path));
  const auto version = in.get<std::uint32_t>("version");
  if (version != kAgentFormatVersion)
    throw IoError(fmt::format("{}: agent format version {} is not supported (this build reads {})", path, version, kAgentFormatVersion));
  if (!checksum_matches(bytes)) throw IoError(fmt::format("{}: corrupt or truncated agent file (checksum mismatch)", path));

  const auto header_size = in.get<std::uint64_t>("header length");
  if (header_size > in.remaining()) throw IoError(fmt::format("{}: truncated agent file (header length {})", path, header_size));
  LoadedAgent loaded;
  TileCodingSpec coding;
  SarsaSettings settings;
  std::size_t sets = 1;
  try {
    const auto header = parse_json(in.take(header_size, "header"), "the header");
    loaded.info.task = task_from_json(header.at("task"));
    loaded.info.seed = json_integer<std::uint64_t>(header.at("seed"), "seed");
    loaded.info.episodes_trained = json_integer<long>(header.at("episodes_trained"), "episodes_trained", 0);
    const auto& c = header.at("tile_coding");
    coding.layout = parse_layout(c.at("layout").get<std::string>());
    coding.tilings = json_integer<int>(c.at("tilings"), "tilings", 1);
    coding.tiles = json_integers<int>(c.at("tiles"), "tiles", 1);
    coding.table_size = json_integer<std::size_t>(c.at("table_size"), "table_size");
    const auto& s = header.at("sarsa");
    settings.alpha = s.at("alpha").get<double>();
    settings.lambda = s.at("lambda").get<double>();
    settings.gamma = s.at("gamma").get<double>();
    settings.epsilon = s.at("epsilon").get<double>();
    settings.trace_cutoff = s.at("trace_cutoff").get<double>();
    if (coding.num_variables() != loaded.info.task.num_state_variables())
      throw InputError(
          fmt::format("tile coding covers {} variables but the task has {}", coding.num_variables(), loaded.info.task.num_state_variables()));
    sets = header.contains("weight_sets") ? json_integer<std::size_t>(header.at("weight_sets"), "weight_sets") : 1;
    if (sets < 1 || sets > kMaxWeightSets) throw InputError(fmt::format("weight_sets must be in 1..{}, got {}", kMaxWeightSets, sets));
    std::shared_ptr<const TileCoder> coder(make_tile_coder(coding));
    // The weights the header describes must be in the file before any is allocated: a header
    // edited to a huge table would otherwise ask for terabytes.
    const long double described = static_cast<long double>(coder->num_features()) * loaded.info.task.num_actions() * static_cast<long double>(sets);
    const long double needed = described * sizeof(double) + static_cast<long double>(sets + 1) * sizeof(std::uint64_t);  // weights, counts, checksum
    if (needed > static_cast<long double>(in.remaining()))
      throw InputError(fmt::format("the header describes {} weights, more than the file's {} bytes hold", static_cast<double>(described), bytes.size()));
    loaded.agent = std::make_unique<SarsaLambda>(coder, loaded.info.task.num_actions(), settings, seed);
    for (std::size_t k = 1; k < sets; ++k)
      loaded.others.push_back(std::make_unique<SarsaLambda>(coder, loaded.info.task.num_actions(), settings, derive_seed(seed, k)));
  } catch (const nlohmann::json::exception& e) {
    throw IoError(fmt::format("{}: bad agent header: {}", path, e.what()));
  } catch (const InputError& e) {
    throw IoError(fmt::format("{}: bad agent header: {}", path, e.what()));
  }

  for (std::size_t k = 0; k < sets; ++k) {
    auto& weights = (k == 0 ? *loaded.agent : *loaded.others[k - 1]).mutable_weights();
    const auto count = in.get<std::uint64_t>("weight count");
    if (count != weights.size()) throw IoError(fmt::format("{}: {} weights stored, but its header describes {}", path, count, weights.size()));
    const std::string data = in.take(count * sizeof(double), "weights");
    std::memcpy(weights.data(), data.data(), data.size());
    for (std::size_t i = 0; i < weights.size(); ++i)
      if (!std::isfinite(weights[i]))
        throw IoError(fmt::format("{}: weight {} of set {} is {} (a Q-value must be finite)", path, i, k, weights[i]));
  }
  if (in.remaining() != sizeof(std::uint64_t)) throw IoError(fmt::format("{}: unexpected bytes after the weights", path));
  return loaded;
}

}  // namespace game

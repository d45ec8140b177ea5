#pragma once
// Saving and loading a tile-coded Sarsa(lambda) agent.
//
// File layout (little-endian), version 1:
//   8 bytes   magic "GAMEAGNT"
//   u32       format version
//   u64       header length H, then H bytes of JSON: {"task": {name, state_variables,
//             actions}, "tile_coding": {layout, tilings, tiles, table_size}, "sarsa": {alpha,
//             lambda, gamma, epsilon, trace_cutoff}, "seed", "episodes_trained", "weight_sets"}
//   per weight set (S = weight_sets, 1 when absent; Keepaway keepers with their own weights
//   store one set per keeper):
//   u64       weight count W (= actions x features), then W float64 weights
//   u64       FNV-1a 64 checksum of every byte before it
// The loader checks each part and names the file and what is wrong: not an agent file, a
// version it does not know, a truncated or corrupt file, or a header that does not fit the
// weights.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "envs/environment.h"
#include "rl/sarsa_lambda.h"

namespace game {

inline constexpr std::uint32_t kAgentFormatVersion = 1;

struct AgentInfo {
  TaskSpec task;
  std::uint64_t seed = 0;
  long episodes_trained = 0;
};

inline constexpr std::size_t kMaxWeightSets = 64;

struct LoadedAgent {
  AgentInfo info;
  std::unique_ptr<SarsaLambda> agent;                // the first weight set
  std::vector<std::unique_ptr<SarsaLambda>> others;  // any further sets, in order

  // Every weight set, in file order.
  std::vector<const SarsaLambda*> weight_sets() const;
  // Moves every weight set out, in file order.
  std::vector<std::unique_ptr<SarsaLambda>> release_weight_sets();
};

// Written atomically (temporary file, then rename).
void save_agent(const std::string& path, const SarsaLambda& agent, const AgentInfo& info);

// Several agents with the same tile coding and settings (one per keeper) in one file.
void save_agents(const std::string& path, const std::vector<const SarsaLambda*>& agents, const AgentInfo& info);

// `seed` seeds the loaded agent's action selection (set k > 0: derive_seed(seed, k)). Throws IoError on any problem.
LoadedAgent load_agent(const std::string& path, std::uint64_t seed = 0);

// The checksum an agent file ends with: FNV-1a 64 over every byte before it.
std::uint64_t agent_file_checksum(const char* data, std::size_t size);

}  // namespace game

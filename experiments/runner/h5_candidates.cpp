#include "experiments/runner/h5_candidates.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "experiments/runner/search_summary.h"
#include "search/genetic_operators.h"
#include "util/errors.h"
#include "util/random.h"

namespace game {

namespace {

constexpr std::size_t kMaxElites = 10;
constexpr double kMaxEnumerated = 2e6;  // mappings the stratified strategy may score

class CandidateList {
 public:
  explicit CandidateList(MappedFitness& fitness) : fitness_(fitness) {}
  void add(const std::string& name, const std::string& origin, const IntertaskMapping& mapping) {
    const auto found = index_.find(mapping.id());
    if (found != index_.end()) {
      auto& by = agents_[found->second].found_by;
      if (std::find(by.begin(), by.end(), origin) == by.end()) by.push_back(origin);
      return;
    }
    index_[mapping.id()] = agents_.size();
    agents_.push_back({name, "", mapping, {origin}, fitness_.fitness(mapping), nlohmann::json::object()});
  }
  std::vector<TransferAgent> take() { return std::move(agents_); }

 private:
  MappedFitness& fitness_;
  std::vector<TransferAgent> agents_;
  std::map<std::string, std::size_t> index_;
};

// A variable's name as a folder name: "min_dist(K3,T)" -> "min_dist_K3_T".
std::string folder_name(const std::string& name) {
  std::string out;
  for (char c : name) {
    const bool plain = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
    if (plain)
      out += c;
    else if (!out.empty() && out.back() != '_')
      out += '_';
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out;
}

// Mapping number `index` of a space whose genes take `values` each, most significant gene first.
std::vector<int> genes_of(long index, int genes, int values) {
  std::vector<int> out(static_cast<std::size_t>(genes));
  for (int g = genes - 1; g >= 0; --g, index /= values) out[static_cast<std::size_t>(g)] = static_cast<int>(index % values);
  return out;
}

void add_stratified(CandidateList& list, MappedFitness& fitness, const H5Config& config) {
  const MappingSpace s = fitness.space();
  const double states = std::pow(s.source_variables, s.target_variables), actions = std::pow(s.source_actions, s.target_actions);
  if (states * actions > kMaxEnumerated)
    throw InputError(fmt::format("h5 candidates: 'stratified' scores all {:g} mappings, more than {:g}; use \"strategy\": \"perturb\"",
                                 states * actions, kMaxEnumerated));
  for (long si = 0; si < static_cast<long>(states); ++si) {
    std::vector<std::pair<double, IntertaskMapping>> scored;
    for (long ai = 0; ai < static_cast<long>(actions); ++ai) {
      IntertaskMapping m{genes_of(si, s.target_variables, s.source_variables), genes_of(ai, s.target_actions, s.source_actions)};
      scored.emplace_back(fitness.fitness(m), m);
    }
    std::stable_sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    const int k = std::min<int>(config.per_state, static_cast<int>(scored.size()));
    for (int r = 0; r < k; ++r) {
      const std::size_t rank =
          k == 1 ? 0 : static_cast<std::size_t>(std::lround(static_cast<double>(r) * static_cast<double>(scored.size() - 1) / (k - 1)));
      list.add(fmt::format("s{:02d}-r{}", si, r), "stratified", scored[rank].second);
    }
  }
}

void add_perturbed(CandidateList& list, const ExperimentData& data, const IntertaskMapping& hand, const H5Config& config, Rng& rng) {
  const MappingSpace s = data.fitness.space();
  std::vector<int> genes(static_cast<std::size_t>(s.target_variables + s.target_actions));
  for (std::size_t g = 0; g < genes.size(); ++g) genes[g] = static_cast<int>(g);
  for (std::size_t i = 0; i + 1 < genes.size(); ++i) std::swap(genes[i], genes[i + rng.below(genes.size() - i)]);
  const TaskSpec& target = data.models.bank.task();
  for (int k = 0; k < std::min<int>(config.perturbations, static_cast<int>(genes.size())); ++k) {
    const int g = genes[static_cast<std::size_t>(k)];
    IntertaskMapping m = hand;
    const bool state = g < s.target_variables;
    std::vector<int>& chromosome = state ? m.state : m.action;
    const auto j = static_cast<std::size_t>(state ? g : g - s.target_variables);
    const int values = state ? s.source_variables : s.source_actions;
    if (values < 2) continue;
    chromosome[j] = static_cast<int>((static_cast<std::uint64_t>(chromosome[j]) + 1 + rng.below(static_cast<std::uint64_t>(values - 1))) %
                                     static_cast<std::uint64_t>(values));
    list.add(fmt::format("perturb-{}-{}", state ? "state" : "action", folder_name(state ? target.state_variables[j].name : target.actions[j])),
             "perturbed", m);
  }
  for (int k = 0; k < config.random; ++k) list.add(fmt::format("random-{:02d}", k), "random", random_mapping(s, rng));
}

}  // namespace

std::vector<TransferAgent> h5_candidates(const ExperimentData& data, const IntertaskMapping& hand_coded,
                                         const std::vector<std::pair<std::string, IntertaskMapping>>& searched, const H5Config& config,
                                         std::uint64_t seed) {
  CandidateList list(data.fitness);
  list.add("hand-coded", "hand-coded", hand_coded);
  for (const auto& [searcher, search] : data.searches) list.add("best-" + searcher, searcher, mapping_of(best_trial(search)));
  for (const auto& [objective, mapping] : searched) list.add("searched-" + objective, "search:" + objective, mapping);
  for (const auto& [searcher, search] : data.searches) {
    const nlohmann::json& trial = best_trial(search);
    if (!trial.contains("archive")) continue;
    std::vector<std::pair<double, IntertaskMapping>> elites;
    for (const auto& cell : trial["archive"]) elites.emplace_back(cell["fitness"].get<double>(), mapping_of(cell));
    std::stable_sort(elites.begin(), elites.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    for (std::size_t k = 0; k < std::min(kMaxElites, elites.size()); ++k)
      list.add(fmt::format("elite-{}-{:02d}", searcher, k), searcher + " elite", elites[k].second);
  }
  Rng rng(seed);
  if (config.strategy == "stratified")
    add_stratified(list, data.fitness, config);
  else
    add_perturbed(list, data, hand_coded, config, rng);
  return list.take();
}

}  // namespace game

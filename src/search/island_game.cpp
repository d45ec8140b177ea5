#include "search/island_game.h"

#include <fmt/format.h>

#include "search/game_population.h"
#include "search/search_log.h"
#include "util/errors.h"
#include "util/random.h"
#include "util/seed_streams.h"

namespace game {

void IslandSettings::validate() const {
  if (islands < 1) throw InputError(fmt::format("islands: the number of islands must be >= 1, got {}", islands));
  if (interval < 1) throw InputError(fmt::format("islands: the migration interval must be >= 1 generation, got {}", interval));
}

nlohmann::json IslandSettings::to_json() const {
  return {{"islands", islands}, {"interval", interval}, {"topology", "ring"}, {"migrants", 1}, {"replacement", "fair"}};
}

namespace {

// An island on the rank that runs it.
struct Island {
  int index = 0;
  long budget = 0;
  std::uint64_t seed = 0;
  int generations = 0;
  std::unique_ptr<MappingFitness> fitness;
  std::unique_ptr<SearchLog> log;
  std::unique_ptr<GamePopulation> population;
};

// What every rank learns of every island between epochs: its best (the migrant it sends),
// its least fit (whether the migrant it gets replaces it) and whether its budget is left.
struct IslandStatus {
  IntertaskMapping best;
  double fitness = 0;
  double worst = 0;
  bool active = false;
  int generations = 0;
};

// Every rank's texts of its islands' JSON, merged into one array in island order.
std::vector<nlohmann::json> gather_islands(Cluster& ranks, const nlohmann::json& mine, int islands) {
  std::vector<nlohmann::json> all(static_cast<std::size_t>(islands));
  for (const std::string& text : ranks.all_gather(mine.dump()))
    for (const auto& island : nlohmann::json::parse(text)) all[island.at("island").get<std::size_t>()] = island;
  return all;
}

// The islands this rank runs: island i on rank i mod size, with its share of the budget.
std::vector<Island> local_islands(const GameSettings& game, const FitnessMaker& make_fitness, int n, long total_fes, std::uint64_t seed,
                                  const Cluster& ranks) {
  std::vector<Island> local;
  for (int i = ranks.rank(); i < n; i += ranks.size()) {
    Island island;
    island.index = i;
    island.budget = total_fes / n + (i < total_fes % n ? 1 : 0);
    island.seed = derive_seed(seed, seed_streams::kIsland, static_cast<std::uint64_t>(i));
    island.fitness = make_fitness();
    island.log = std::make_unique<SearchLog>("game", *island.fitness);
    island.population = std::make_unique<GamePopulation>(game, *island.log, island.fitness->space(), island.budget, island.seed);
    local.push_back(std::move(island));
  }
  return local;
}

// Each local island evolves `interval` generations (fewer where its budget runs out); every
// rank then learns every island's status.
std::vector<IslandStatus> evolve_epoch(std::vector<Island>& local, int interval, int n, Cluster& ranks) {
  nlohmann::json mine = nlohmann::json::array();
  for (Island& island : local) {
    for (int g = 0; g < interval && !island.population->spent(island.budget); ++g, ++island.generations)
      island.population->generation(island.budget);
    const auto [best, fitness] = island.population->best();
    mine.push_back({{"island", island.index},
                    {"state", best.state},
                    {"action", best.action},
                    {"fitness", fitness},
                    {"worst", island.population->worst_fitness()},
                    {"active", !island.population->spent(island.budget)},
                    {"generations", island.generations}});
  }
  std::vector<IslandStatus> status;
  for (const auto& j : gather_islands(ranks, mine, n))
    status.push_back({IntertaskMapping{j.at("state").get<std::vector<int>>(), j.at("action").get<std::vector<int>>()},
                      j.at("fitness").get<double>(), j.at("worst").get<double>(), j.at("active").get<bool>(), j.at("generations").get<int>()});
  return status;
}

// Synchronous ring migration: every island's migrant is its best before any arrives. Every
// rank records every migration; the rank of the island that receives one applies it.
void migrate_in_ring(std::vector<Island>& local, const std::vector<IslandStatus>& status, int epoch, nlohmann::json& migrations) {
  const int n = static_cast<int>(status.size());
  for (int to = 0; to < n; ++to) {
    const IslandStatus& target = status[static_cast<std::size_t>(to)];
    if (!target.active) continue;  // a spent island evolves no more
    const int from = (to + n - 1) % n;
    const IslandStatus& migrant = status[static_cast<std::size_t>(from)];
    const bool accepted = migrant.fitness > target.worst;
    for (Island& island : local)
      if (island.index == to && island.population->immigrate(migrant.best, migrant.fitness) != accepted)
        throw ProgrammingError("island_game: an island's replacement disagrees with the ring's record");
    migrations.push_back({{"epoch", epoch},
                          {"generation", target.generations},
                          {"from", from},
                          {"to", to},
                          {"fitness", migrant.fitness},
                          {"state", migrant.best.state},
                          {"action", migrant.best.action},
                          {"accepted", accepted}});
  }
}

// Every island's search result, gathered in island order.
std::vector<nlohmann::json> island_results(std::vector<Island>& local, int n, Cluster& ranks) {
  nlohmann::json mine = nlohmann::json::array();
  for (Island& island : local) {
    const SearchResult r = island.log->finish();
    mine.push_back({{"island", island.index},
                    {"rank", ranks.rank()},
                    {"seed", island.seed},
                    {"budget", island.budget},
                    {"fitness", r.fitness},
                    {"state", r.best.state},
                    {"action", r.best.action},
                    {"fes", r.fes},
                    {"fes_to_best", r.fes_to_best},
                    {"comparisons", r.comparisons},
                    {"comparisons_to_best", r.comparisons_to_best},
                    {"network_tuples", r.network_tuples},
                    {"seconds", r.seconds},
                    {"trace", r.trace},
                    {"generations", r.generations}});
  }
  return gather_islands(ranks, mine, n);
}

}  // namespace

nlohmann::json run_island_game(const GameSettings& game, const IslandSettings& settings, const FitnessMaker& make_fitness, long total_fes,
                               std::uint64_t seed, Cluster& ranks) {
  const GameSearch check(game);  // validates the GAME settings
  settings.validate();
  const int n = settings.islands;
  if (total_fes < n) throw InputError(fmt::format("islands: the FE budget ({}) must give each of the {} islands at least one FE", total_fes, n));
  std::vector<Island> local = local_islands(game, make_fitness, n, total_fes, seed, ranks);
  nlohmann::json migrations = nlohmann::json::array();
  for (int epoch = 1;; ++epoch) {
    const std::vector<IslandStatus> status = evolve_epoch(local, settings.interval, n, ranks);
    bool any_active = false;
    for (const auto& s : status) any_active = any_active || s.active;
    if (!any_active) break;
    if (n > 1) migrate_in_ring(local, status, epoch, migrations);
  }
  const std::vector<nlohmann::json> islands = island_results(local, n, ranks);
  if (!ranks.is_root()) return nullptr;
  std::size_t best = 0;
  long fes = 0;
  for (std::size_t i = 0; i < islands.size(); ++i) {
    fes += islands[i].at("fes").get<long>();
    if (islands[i].at("fitness").get<double>() > islands[best].at("fitness").get<double>()) best = i;
  }
  return {{"fitness", islands[best].at("fitness")},
          {"state", islands[best].at("state")},
          {"action", islands[best].at("action")},
          {"best_island", best},
          {"fes", fes},
          {"islands", islands},
          {"migrations", migrations}};
}

}  // namespace game

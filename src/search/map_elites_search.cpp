#include "search/map_elites_search.h"

#include <algorithm>
#include <map>
#include <set>
#include <unordered_set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "search/genetic_operators.h"
#include "util/errors.h"
#include "util/config_reader.h"

namespace game {

namespace {

constexpr int kParentRedraws = 10;
constexpr int kNoveltyTries = 100;

int distinct(const std::vector<int>& genes) { return static_cast<int>(std::set<int>(genes.begin(), genes.end()).size()); }

using Archive = std::map<std::vector<int>, ArchiveCell>;

// Each mapping, in order, into its cell: it fills an empty cell or replaces an elite it beats
// (one comparison).
void insert_into(Archive& archive, const std::vector<IntertaskMapping>& mappings, const std::vector<double>& scores, long& comparisons) {
  for (std::size_t i = 0; i < mappings.size(); ++i) {
    const std::vector<int> d = mapping_descriptors(mappings[i]);
    auto it = archive.find(d);
    if (it == archive.end()) {
      archive.emplace(d, ArchiveCell{d, mappings[i], scores[i]});
      continue;
    }
    ++comparisons;
    if (scores[i] > it->second.fitness) it->second = ArchiveCell{d, mappings[i], scores[i]};
  }
}

}  // namespace

std::vector<int> mapping_descriptors(const IntertaskMapping& mapping) { return {distinct(mapping.action), distinct(mapping.state)}; }

MapElitesSettings MapElitesSettings::from_json(const nlohmann::json& j) {
  ConfigReader reader(j, "map-elites settings");
  MapElitesSettings s;
  reader.read("initial", s.initial);
  reader.read("batch", s.batch);
  reader.read("tournament", s.tournament);
  reader.read("crossover_rate", s.crossover_rate);
  reader.read("mutation_rate", s.mutation_rate);
  read_crossover(reader, s.crossover);
  reader.read("novel", s.novel);
  reader.refuse_unknown();
  return s;
}

nlohmann::json MapElitesSettings::to_json() const {
  return {{"initial", initial},
          {"batch", batch},
          {"tournament", tournament},
          {"crossover_rate", crossover_rate},
          {"mutation_rate", mutation_rate},
          {"crossover", crossover_name(crossover)},
          {"novel", novel}};
}

MapElitesSearch::MapElitesSearch(const MapElitesSettings& s) : settings_(s) {
  if (s.initial < 1) throw InputError(fmt::format("map-elites: initial must be >= 1, got {}", s.initial));
  if (s.batch < 1) throw InputError(fmt::format("map-elites: batch must be >= 1, got {}", s.batch));
  if (s.tournament < 1) throw InputError(fmt::format("map-elites: tournament size must be >= 1, got {}", s.tournament));
  if (!(s.crossover_rate >= 0 && s.crossover_rate <= 1))
    throw InputError(fmt::format("map-elites: crossover rate must be in [0, 1], got {}", s.crossover_rate));
  if (!(s.mutation_rate >= 0 && s.mutation_rate <= 1))
    throw InputError(fmt::format("map-elites: mutation rate must be in [0, 1], got {}", s.mutation_rate));
}

nlohmann::json MapElitesSearch::settings_json() const { return settings_.to_json(); }

SearchResult MapElitesSearch::run(MappingFitness& fitness, long budget_fes, std::uint64_t seed) const {
  if (budget_fes < 1) throw InputError(fmt::format("map-elites: the FE budget must be >= 1, got {}", budget_fes));
  const MappingSpace space = fitness.space();
  Rng rng(seed);
  SearchLog log(name(), fitness);
  long& comparisons = log.comparison_counter();
  Archive archive;

  std::unordered_set<std::string> evaluated;  // ids of the mappings evaluated, when novel
  std::vector<IntertaskMapping> first;
  for (long i = 0; i < settings_.initial && i < budget_fes; ++i) {
    first.push_back(random_mapping(space, rng));
    if (settings_.novel) evaluated.insert(first.back().id());
  }
  insert_into(archive, first, log.evaluate_batch(first), comparisons);

  while (log.fes() < budget_fes) {
    std::vector<const ArchiveCell*> elites;
    std::vector<double> elite_fitness;
    for (const auto& [d, cell] : archive) elites.push_back(&cell), elite_fitness.push_back(cell.fitness);
    auto pick = [&] { return elites[tournament(elite_fitness, settings_.tournament, rng, comparisons)]; };
    std::vector<IntertaskMapping> brood;
    std::vector<long> made_at;
    auto room = [&] { return static_cast<int>(brood.size()) < settings_.batch && log.fes() + static_cast<long>(brood.size()) < budget_fes; };
    while (room()) {
      const ArchiveCell& p1 = *pick();
      std::vector<IntertaskMapping> children;
      if (elites.size() > 1 && rng.uniform() < settings_.crossover_rate) {
        const ArchiveCell* p2 = &p1;
        for (int attempt = 0; attempt < kParentRedraws && p2 == &p1; ++attempt) {
          p2 = pick();
          ++comparisons;
        }
        ++comparisons;
        const Chromosome chromosome = rng.uniform() < 0.5 ? Chromosome::State : Chromosome::Action;
        if (settings_.crossover == CrossoverKind::OnePoint) {
          auto [c1, c2] = one_point_crossover(p1.elite, p2->elite, chromosome, rng);
          children = {c1, c2};
        } else {
          children = {fusion_crossover(p1.elite, p1.fitness, p2->elite, p2->fitness, chromosome, rng)};
        }
      } else {
        children = {p1.elite};
      }
      for (auto& child : children) {
        if (!room()) break;
        uniform_mutation(child, settings_.mutation_rate, space, rng);
        ++comparisons;
        // A child evaluated before (in this batch or an earlier one) would cost an FE for
        // nothing: it is mutated again, up to kNoveltyTries times.
        for (int t = 0; settings_.novel && t < kNoveltyTries && evaluated.count(child.id()); ++t) {
          ++comparisons;
          uniform_mutation(child, settings_.mutation_rate, space, rng);
        }
        if (settings_.novel) evaluated.insert(child.id());
        brood.push_back(std::move(child));
        made_at.push_back(comparisons);
      }
    }
    const std::vector<double> scores = log.evaluate_batch(brood, made_at);
    insert_into(archive, brood, scores, comparisons);
    double best = 0;
    for (const auto& [d, cell] : archive) best = std::max(best, cell.fitness);
    log.log_generation(best);
  }
  SearchResult result = log.finish();
  for (const auto& [d, cell] : archive) result.archive.push_back(cell);
  return result;
}

}  // namespace game

#pragma once
// The genetic operators of GAME (a non-binary GA over the two chromosomes of a mapping: the
// state genes and the action genes). Crossover works inside one chromosome, never across.

#include <utility>
#include <vector>

#include "mapping/intertask_mapping.h"
#include "util/random.h"

namespace game {

enum class Chromosome { State, Action };

// Genes uniform in their ranges.
IntertaskMapping random_mapping(const MappingSpace& space, Rng& rng);

// A cut after position c (1 <= c < length, uniform) in `chromosome`: child 1 takes parent 1's
// genes before the cut and parent 2's after, child 2 the reverse; the other chromosome is
// copied from the child's first parent. A one-gene chromosome has no cut: the parents are copied.
std::pair<IntertaskMapping, IntertaskMapping> one_point_crossover(const IntertaskMapping& p1, const IntertaskMapping& p2, Chromosome chromosome,
                                                                  Rng& rng);

// One child: in `chromosome`, where the parents agree it copies them; where they differ it
// takes parent 1's gene with probability f1 / (f1 + f2), else parent 2's. The other chromosome
// is copied from the fitter parent (parent 1 on a tie).
IntertaskMapping fusion_crossover(const IntertaskMapping& p1, double f1, const IntertaskMapping& p2, double f2, Chromosome chromosome, Rng& rng);

// Each gene, with probability `rate`, is redrawn uniformly from its range (it may redraw its
// old value). Returns whether any gene changed.
bool uniform_mutation(IntertaskMapping& mapping, double rate, const MappingSpace& space, Rng& rng);

// Indices of `scores` from the fittest down (a stable full sort, ties in index order), counting
// every comparison the sort makes: the ranking GAME's elitism takes its top k from.
std::vector<std::size_t> rank_by_fitness(const std::vector<double>& scores, long& comparisons);

// Index of the fittest of k individuals drawn uniformly with replacement (k - 1 comparisons).
std::size_t tournament(const std::vector<double>& fitness, int k, Rng& rng, long& comparisons);

}  // namespace game

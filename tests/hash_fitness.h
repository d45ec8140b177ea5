#pragma once
// A toy fitness for the search tests with (almost surely) distinct values for distinct
// mappings: every single action score is a hash of (state genes, target action, source action)
// spread over [0.2, 0.8]. It records every full mapping evaluated, with its fitness.

#include <cstdint>
#include <utility>
#include <vector>

#include "search/mapping_fitness.h"
#include "util/random.h"

namespace game::testing {

class HashFitness final : public MappingFitness {
 public:
  explicit HashFitness(MappingSpace space) : space_(space) {}
  MappingSpace space() const override { return space_; }
  double action_score(const std::vector<int>& state, int a, int b) override {
    std::uint64_t h = 0x12345678ULL + static_cast<std::uint64_t>(a) * 977 + static_cast<std::uint64_t>(b) * 131;
    for (int g : state) h = h * 1000003ULL + static_cast<std::uint64_t>(g) + 1;
    const std::uint64_t mixed = splitmix64(h);
    return 0.2 + 0.6 * static_cast<double>(mixed >> 11) * 0x1.0p-53;
  }
  double fitness(const IntertaskMapping& m) override {
    const double f = MappingFitness::fitness(m);
    seen.emplace_back(m, f);
    return f;
  }
  std::vector<std::pair<IntertaskMapping, double>> seen;

 private:
  MappingSpace space_;
};

}  // namespace game::testing

#pragma once
// The discriminative fitness (this project's score for the H5 study): the paper's fitness asks
// only whether the target network of a_t fits the mapped tuples of chi_A[a_t], so mapping every
// target action onto one source action whose dynamics all of them fit moderately scores well
// (the collapse the paper blames for H5's failure). This score asks whether the mapped tuples
// single out their own target action: for each target action a with b = chi_A[a],
//   score(a) = f(a, b) - mean over a' != a of f(a', b),
// f(a, b) the paper's single action score (mean over j of 1 - MSE of network (a, j) on b's
// mapped tuples). A collapsed action mapping scores near 0; one whose source actions move the
// mapped state as their own target actions do, and unlike the others, scores high. It is a sum
// over action genes like the paper's, so every searcher (MASTER and exact-actions too) can use
// it; a single action score costs v of the paper's.

#include "fitness/mapped_fitness.h"

namespace game {

class DiscriminativeFitness final : public MappingFitness {
 public:
  DiscriminativeFitness(const TransitionBank& target_models, const TransitionDataset& source_data) : paper_(target_models, source_data) {}

  MappingSpace space() const override { return paper_.space(); }
  double action_score(const std::vector<int>& state, int target_action, int source_action) override;
  long action_cost(int target_action, int source_action) const override {
    return static_cast<long>(paper_.space().target_actions) * paper_.action_cost(target_action, source_action);
  }
  MappedFitness& paper() { return paper_; }

 private:
  MappedFitness paper_;
};

}  // namespace game

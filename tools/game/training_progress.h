#pragma once
// The progress line of a transition-bank training (models/transition_trainer.h), as `game models
// train` and Python's gamerl.train_models show it on stderr: the stage, its share done, the
// time spent and an estimate of the time left; at the end, the networks trained.

#include <cstddef>
#include <string>

#include "game/progress.h"

namespace game::cli {

class TrainingProgress {
 public:
  explicit TrainingProgress(const std::string& task) : progress_("models train " + task) {}
  // What the trainer's progress callback is told: a stage and the share of all work done (0..1).
  void update(const std::string& stage, double done);
  void finish(std::size_t networks);

 private:
  Progress progress_;
};

}  // namespace game::cli

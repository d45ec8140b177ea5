#pragma once
// The measured benefit of transferring through one mapping, from its transfer trials, as the
// H5 study correlates it with the offline scores. Three measures, each a mean over trials in
// the domain's unit, with the sign that makes "higher is better" (`oriented`):
//   time_to_threshold  Mountain Car: environment steps (all of them when never reached);
//                      Keepaway: simulated hours (all it ran when never reached)     sign -1
//   jump_start         Mountain Car: mean steps per episode over the first jump_episodes (-1);
//                      Keepaway: the trials' jump_start_seconds, first 100 episodes  (+1)
//   area_under_curve   Mountain Car: mean steps per episode over the first auc_episodes (-1);
//                      Keepaway: the mean windowed episode seconds over [0, max_hours],
//                      its last value carried on after the trial stopped             (+1)

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace game {

const std::vector<std::string>& benefit_names();

struct BenefitSpec {
  std::string domain;  // "mountain-car" or "keepaway"
  int jump_episodes = 10;
  int auc_episodes = 100;
  double max_hours = 30;
  double curve_step_hours = 0.25;
};

// The time to threshold of one trial file, in the domain's unit.
double trial_time(const BenefitSpec& spec, const nlohmann::json& trial);

// A trial's first `episodes` episodes as online re-ranking sees them: the performance (higher is
// better: minus the mean steps in Mountain Car; Keepaway: its jump_start_seconds, whatever
// `episodes` says, as its trials record only the first 100 episodes' mean) and their cost in
// the time unit (steps; simulated hours).
struct EarlyLook {
  double performance = 0;
  double cost = 0;
};
EarlyLook early_look(const BenefitSpec& spec, const nlohmann::json& trial, int episodes);

// {"time_to_threshold", "jump_start", "area_under_curve" (raw means), "reached" (trials that
// reached the threshold), "oriented": {name: sign * mean}, "sign": {name: +-1}}.
nlohmann::json benefit_measures(const BenefitSpec& spec, const std::vector<nlohmann::json>& trials);

}  // namespace game

#include "experiments/runner/h5_benefits.h"

#include <algorithm>

#include <fmt/format.h>

#include "util/errors.h"

namespace game {

namespace {

constexpr int kKeepawayJumpEpisodes = 100;  // the episodes behind a Keepaway trial's jump_start_seconds

double mean_of(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / static_cast<double>(v.size());
}

double mean_steps(const nlohmann::json& trial, int episodes) {
  const auto steps = trial.at("steps").get<std::vector<double>>();
  const std::size_t n = std::min(steps.size(), static_cast<std::size_t>(episodes));
  return mean_of(std::vector<double>(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(n)));
}

// Keepaway: the sampled windowed curve (every curve_step_hours) padded with its last value to max_hours.
double curve_area(const BenefitSpec& spec, const nlohmann::json& trial) {
  auto seconds = trial.at("curve_seconds").get<std::vector<double>>();
  const auto points = static_cast<std::size_t>(spec.max_hours / spec.curve_step_hours + 1e-9);
  if (seconds.empty()) return trial.at("jump_start_seconds").get<double>();
  seconds.resize(std::max(points, seconds.size()), seconds.back());
  seconds.resize(std::max<std::size_t>(points, 1));
  return mean_of(seconds);
}

}  // namespace

const std::vector<std::string>& benefit_names() {
  static const std::vector<std::string> names{"time_to_threshold", "jump_start", "area_under_curve"};
  return names;
}

double trial_time(const BenefitSpec& spec, const nlohmann::json& trial) {
  return spec.domain == "keepaway" ? trial.at("hours").get<double>() : trial.at("steps_to_threshold").get<double>();
}

EarlyLook early_look(const BenefitSpec& spec, const nlohmann::json& trial, int episodes) {
  if (spec.domain == "keepaway") {
    const double seconds = trial.at("jump_start_seconds").get<double>();
    const double n = std::min<double>(kKeepawayJumpEpisodes, trial.at("episodes").get<double>());
    return {seconds, n * seconds / 3600.0};
  }
  const double mean = mean_steps(trial, episodes);
  const auto steps = trial.at("steps").get<std::vector<double>>();
  return {-mean, mean * static_cast<double>(std::min(steps.size(), static_cast<std::size_t>(episodes)))};
}

nlohmann::json benefit_measures(const BenefitSpec& spec, const std::vector<nlohmann::json>& trials) {
  if (spec.domain != "mountain-car" && spec.domain != "keepaway")
    throw ProgrammingError(fmt::format("h5 benefits: unknown domain '{}'", spec.domain));
  const bool keepaway = spec.domain == "keepaway";
  std::vector<double> time, jump, area;
  int reached = 0;
  for (const auto& t : trials) {
    time.push_back(trial_time(spec, t));
    reached += keepaway ? !t.at("hours_to_threshold").is_null() : !t.at("episodes_to_threshold").is_null();
    jump.push_back(keepaway ? t.at("jump_start_seconds").get<double>() : mean_steps(t, spec.jump_episodes));
    area.push_back(keepaway ? curve_area(spec, t) : mean_steps(t, spec.auc_episodes));
  }
  const double later = keepaway ? 1 : -1;
  nlohmann::json j = {{"time_to_threshold", mean_of(time)}, {"jump_start", mean_of(jump)}, {"area_under_curve", mean_of(area)}, {"reached", reached}};
  j["sign"] = {{"time_to_threshold", -1}, {"jump_start", later}, {"area_under_curve", later}};
  for (const auto& name : benefit_names()) j["oriented"][name] = j["sign"][name].get<double>() * j[name].get<double>();
  return j;
}

}  // namespace game

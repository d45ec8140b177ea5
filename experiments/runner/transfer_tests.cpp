#include "experiments/runner/transfer_tests.h"

#include <fmt/format.h>

#include "experiments/runner/transfer_domain.h"
#include "stats/rank_sum.h"
#include "stats/summary.h"

namespace game {

nlohmann::json time_summary(const std::vector<double>& times, const std::string& unit) {
  const SampleSummary s = summarize(times);
  return {{"mean_" + unit, s.mean}, {"median_" + unit, s.median}, {"q1_" + unit, s.q1}, {"q3_" + unit, s.q3}};
}

const nlohmann::json& TransferTests::test(const std::string& hypothesis, const std::string& a, const std::string& b, const std::string& claim) {
  const RankSumResult r = rank_sum_test(times_.at(a), times_.at(b));
  const double median_a = summarize(times_.at(a)).median, median_b = summarize(times_.at(b)).median;
  rows_.push_back({{"hypothesis", hypothesis},
                   {"claim", claim},
                   {"a", a},
                   {"b", b},
                   {"u", r.u},
                   {"p", r.p},
                   {"method", r.method},
                   {"median_a", median_a},
                   {"median_b", median_b},
                   {"a_faster_significantly", r.p < 0.05 && median_a < median_b},
                   {"a_slower_significantly", r.p < 0.05 && median_a > median_b}});
  return rows_.back();
}

bool TransferTests::claim(const std::string& hypothesis, const std::string& a, const std::string& b, const std::string& claim, const char* refuted_by,
                          const std::string& unit, std::vector<std::string>& evidence) {
  const nlohmann::json row = test(hypothesis, a, b, claim);
  const bool holds = !row[refuted_by].get<bool>();
  evidence.push_back(fmt::format("{}: {} (median {} {:g} vs {:g}, p = {:.3g})", claim, holds ? "holds" : "refuted", unit,
                                 row["median_a"].get<double>(), row["median_b"].get<double>(), row["p"].get<double>()));
  return holds;
}

nlohmann::json h5_row(const std::vector<TransferAgent>& agents, const TimesByAgent& times, const std::string& method, const std::string& mappings) {
  std::vector<double> fitness_values, mean_times;
  for (const TransferAgent& agent : agents) {
    if (agent.method != method || agent.by_trial()) continue;  // one mapping each
    fitness_values.push_back(agent.fitness);
    mean_times.push_back(-summarize(times.at(agent.name)).mean);
  }
  const double rho = spearman(fitness_values, mean_times);
  return {{"id", "H5"},
          {"claim", "a higher offline fitness means faster transfer (Spearman rho > 0 between fitness and -time)"},
          {"supported", rho > 0},
          {"evidence", fmt::format("Spearman rho = {:.3f} over {} {}", rho, fitness_values.size(), mappings)}};
}

}  // namespace game

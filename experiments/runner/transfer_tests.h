#pragma once
// The statistics of the transfer trials that every domain's summary reports: times to
// threshold per agent, their summary in the domain's unit, and rank-sum tests between agents
// as the hypotheses name them.

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace game {

struct TransferAgent;

using TimesByAgent = std::map<std::string, std::vector<double>>;

// {"mean_UNIT", "median_UNIT", "q1_UNIT", "q3_UNIT"} of a sample.
nlohmann::json time_summary(const std::vector<double>& times, const std::string& unit);

// The rank-sum tests of a summary, in the order they are asked for.
class TransferTests {
 public:
  explicit TransferTests(const TimesByAgent& times) : times_(times) {}

  // Row {"hypothesis", "claim", "a", "b", "u", "p", "method", "median_a", "median_b",
  // "a_faster_significantly", "a_slower_significantly"} (alpha 0.05), also kept in rows().
  const nlohmann::json& test(const std::string& hypothesis, const std::string& a, const std::string& b, const std::string& claim = "");
  // Tests `claim` (a's time against b's) and says whether it holds: it is refuted by a
  // significant difference the other way (`refuted_by`: "a_faster_significantly" or
  // "a_slower_significantly"); `evidence` gets one line.
  bool claim(const std::string& hypothesis, const std::string& a, const std::string& b, const std::string& claim, const char* refuted_by,
             const std::string& unit, std::vector<std::string>& evidence);

  const nlohmann::json& rows() const { return rows_; }

 private:
  const TimesByAgent& times_;
  nlohmann::json rows_ = nlohmann::json::array();
};

// A domain's hypotheses and the rank-sum rows behind them, as its summary reports them.
struct Hypotheses {
  nlohmann::json rows;
  nlohmann::json tests;
};

// H5 in the paper's words: Spearman's rho between the offline fitness of the mappings of the
// agents whose method is `method` (one mapping each: an agent over a searcher's trials is left
// out) and minus their mean time to threshold ("supported" when rho > 0); `mappings` names them
// in the evidence.
nlohmann::json h5_row(const std::vector<TransferAgent>& agents, const TimesByAgent& times, const std::string& method, const std::string& mappings);

}  // namespace game

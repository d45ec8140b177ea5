// `game stats ranksum`.

#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "game/cli.h"
#include "stats/rank_sum.h"

namespace game::cli {

void register_stats_commands(CLI::App& app, const GlobalOptions&, CommandTable& table) {
  auto* stats = app.add_subcommand("stats", "Statistics on results");
  stats->require_subcommand(1);
  auto a = std::make_shared<std::string>(), b = std::make_shared<std::string>();
  auto* ranksum = stats->add_subcommand("ranksum", "Two-sided Wilcoxon rank-sum (Mann-Whitney U) test, scipy's rules: JSON {u, p, method}");
  ranksum->add_option("--a", *a, "First sample, comma-separated")->required();
  ranksum->add_option("--b", *b, "Second sample, comma-separated")->required();
  table.add(ranksum, [a, b] {
    const RankSumResult r = rank_sum_test(parse_number_list(*a, "--a"), parse_number_list(*b, "--b"));
    std::cout << nlohmann::json{{"u", r.u}, {"p", r.p}, {"method", r.method}}.dump(2) << std::endl;
  });
}

}  // namespace game::cli

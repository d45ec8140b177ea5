#include "envs/keepaway/trace_writer.h"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "envs/keepaway/server_constants.h"

namespace game::keepaway {

namespace {

void write_point(std::ostream& out, Point p) { fmt::print(out, "[{:.3f},{:.3f}]", p.x, p.y); }

}  // namespace

TraceWriter::TraceWriter(std::ostream& out, const KeepawaySmdp& task) : out_(out) {
  const auto& c = task.config();
  fmt::print(out_,
             "{{\"format\":\"game-keepaway-trace\",\"version\":1,\"env\":\"{}\",\"field_size\":{},\"keepers\":{},\"takers\":{},"
             "\"player_radius\":{},\"ball_radius\":{},\"kickable_distance\":{},\"cycle_seconds\":{},\"actions\":[",
             task.spec().name, c.field_size, c.keepers, c.takers, kPlayerRadius, kBallRadius, kKickableDistance, kCycleSeconds);
  for (std::size_t a = 0; a < task.spec().actions.size(); ++a) fmt::print(out_, "{}\"{}\"", a ? "," : "", task.spec().actions[a]);
  out_ << "]}\n";
}

void TraceWriter::cycle(const KeepawaySmdp& task) {
  const KeepawayWorld& w = task.world();
  fmt::print(out_, "{{\"episode\":{},\"cycle\":{},\"ball\":", episode_, task.cycle());
  write_point(out_, w.ball().position);
  out_ << ",\"keepers\":[";
  for (int k = 0; k < w.num_keepers(); ++k) {
    if (k) out_ << ',';
    write_point(out_, w.player(k).position);
  }
  out_ << "],\"takers\":[";
  for (int j = 0; j < w.num_takers(); ++j) {
    if (j) out_ << ',';
    write_point(out_, w.player(w.taker_id(j)).position);
  }
  out_ << "],\"facing\":[";
  for (int p = 0; p < w.num_players(); ++p) fmt::print(out_, "{}{:.3f}", p ? "," : "", w.player(p).facing);
  fmt::print(out_, "],\"taker_cycles\":{}}}\n", task.taker_cycles());
}

void TraceWriter::decision(const KeepawaySmdp& task, int action) {
  const std::string to = action == 0 ? "null" : std::to_string(task.teammates()[static_cast<std::size_t>(action - 1)]);
  fmt::print(out_, "{{\"episode\":{},\"cycle\":{},\"decision\":{{\"keeper\":{},\"action\":\"{}\",\"to\":{}}}}}\n", episode_, task.cycle(),
             task.decider(), task.spec().actions[static_cast<std::size_t>(action)], to);
}

void TraceWriter::end_episode(const KeepawaySmdp& task) {
  fmt::print(out_, "{{\"episode\":{},\"end\":\"{}\",\"cycles\":{},\"seconds\":{:.1f}}}\n", episode_, episode_end_name(task.end()), task.cycle(),
             task.seconds());
}

int TracedPolicy::choose(int keeper, const std::vector<double>& state, long cycle) {
  const int action = inner_.choose(keeper, state, cycle);
  trace_.decision(task_, action);
  return action;
}

}  // namespace game::keepaway

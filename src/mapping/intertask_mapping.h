#pragma once
// An explicit intertask mapping from a target task to a source task (Taylor et al. 2007):
//   state[j]  = the source variable that target variable j maps to (values 0..n-1), and
//   action[i] = the source action that target action i maps to   (values 0..u-1).
// Its id ("0,1,0,1|1,0,2,0,2") is the genes as text, the cache key of fitness evaluations.

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "envs/environment.h"

namespace game {

// The sizes a mapping's genes range over.
struct MappingSpace {
  int target_variables = 0;  // m: state genes
  int source_variables = 0;  // n: values of a state gene
  int target_actions = 0;    // v: action genes
  int source_actions = 0;    // u: values of an action gene

  static MappingSpace between(const TaskSpec& source, const TaskSpec& target) {
    return {target.num_state_variables(), source.num_state_variables(), target.num_actions(), source.num_actions()};
  }
  bool operator==(const MappingSpace& o) const {
    return target_variables == o.target_variables && source_variables == o.source_variables && target_actions == o.target_actions &&
           source_actions == o.source_actions;
  }
};

struct IntertaskMapping {
  std::vector<int> state;
  std::vector<int> action;

  std::string id() const;
  std::string state_id() const;
  bool operator==(const IntertaskMapping& o) const { return state == o.state && action == o.action; }
  bool operator!=(const IntertaskMapping& o) const { return !(*this == o); }

  // Throws InputError naming the gene, its value and the allowed range.
  void validate(const MappingSpace& space) const;
};

// "{x->x, x_dot->x_dot, y->x, y_dot->x_dot | Neutral->Neutral, West->Left, ...}"
std::string describe(const IntertaskMapping& mapping, const TaskSpec& source, const TaskSpec& target);
// {"state": {"x": "x", ...}, "action": {"Neutral": "Neutral", ...}}
nlohmann::json mapping_names_json(const IntertaskMapping& mapping, const TaskSpec& source, const TaskSpec& target);

// "s0,s1,...|a0,a1,..." with genes as indices or as source names ("x,x_dot,x,x_dot|Neutral,Left,
// Right,Left,Right"); validated against the two tasks. Throws InputError naming what is wrong.
IntertaskMapping parse_mapping(const std::string& text, const TaskSpec& source, const TaskSpec& target);

// The hand-coded mapping from `target` to `source`, as their task family states it
// (envs/task_family.h: Mountain Car's is the paper's, Keepaway's Taylor, Stone & Liu's).
// Throws InputError for tasks of different families or a pair without one.
IntertaskMapping hand_coded_mapping(const TaskSpec& source, const TaskSpec& target);

}  // namespace game

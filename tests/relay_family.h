#pragma once
// A third task family, registered from outside the library as a plug-in would be: "relay-N",
// N runners passing a baton away from a chaser, a small multi-decider SMDP in simulated time.
// It exists to prove the seams (issue 28): the conformance suite and the command line run it
// with no edit outside tests/relay_family.{h,cpp}; its dynamics are a toy, not a benchmark.
//
// The runner with the baton decides. Its view: the chaser's distance (m) and how open each
// teammate is (m), in passing order. Hold: one 0.1 s step, the chaser closes by 0.5-1.5 m and
// catches the baton at 0 (terminal). Pass k: two steps; it reaches teammate k with probability
// open_k / 10 (else the chaser intercepts: terminal), and the receiver starts 3-8 m from the
// chaser. Openness drifts by up to 1 m a step. Each step in possession is worth +1; an episode
// is cut off after 2000 steps. Every draw comes from the episode's seed.

#include <memory>

#include "envs/task_family.h"

namespace game::testing {

std::unique_ptr<TaskFamily> make_relay_family();

}  // namespace game::testing

#pragma once
// A dataset's rows as bytes, for a dataset made in parts on other MPI ranks
// (experiments/runner/pipeline.cpp): the rows and the episode count; the task and the other
// metadata are what both sides already hold. Native byte order and float formats: the bytes
// go from rank to rank of one job, never to a file.

#include <string>

#include "data/transition_dataset.h"

namespace game {

std::string rows_to_bytes(const TransitionDataset& data);

// The rows of `bytes` under `metadata`'s task, seed, collection and transition. Throws
// ProgrammingError when the bytes are not rows of that task (a bug: they come from our own
// ranks, never from a file).
TransitionDataset rows_from_bytes(const std::string& bytes, const TransitionDataset& metadata);

}  // namespace game

#include "game/training_progress.h"

#include <fmt/format.h>

namespace game::cli {

void TrainingProgress::update(const std::string& stage, double done) {
  progress_.update([&] {
    const double elapsed = progress_.elapsed_seconds();
    const double left = done > 0.01 ? elapsed * (1 - done) / done : 0;
    return fmt::format("{}  {:.0f}%  {:.0f}s elapsed, about {:.0f}s left", stage, 100 * done, elapsed, left);
  });
}

void TrainingProgress::finish(std::size_t networks) {
  progress_.finish(fmt::format("{} networks trained, {:.1f}s", networks, progress_.elapsed_seconds()));
}

}  // namespace game::cli

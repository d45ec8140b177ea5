#include "game/progress.h"

#include <cstdio>

#include <unistd.h>

#include "distributed/cluster.h"

namespace game::cli {

Progress::Progress(std::string label)
    : label_(std::move(label)), terminal_(::isatty(STDERR_FILENO) != 0), start_(std::chrono::steady_clock::now()), last_(start_) {}

double Progress::elapsed_seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

bool Progress::due() {
  const auto now = std::chrono::steady_clock::now();
  const auto interval = terminal_ ? std::chrono::milliseconds(100) : std::chrono::milliseconds(5000);
  if (now - last_ < interval) return false;
  last_ = now;
  return true;
}

void Progress::print(const std::string& message, bool final) {
  if (!world().is_root()) return;  // one progress line for an MPI job, the root's
  if (terminal_)
    std::fprintf(stderr, "\r\033[K[%s] %s%s", label_.c_str(), message.c_str(), final ? "\n" : "");
  else
    std::fprintf(stderr, "[%s] %s\n", label_.c_str(), message.c_str());
  std::fflush(stderr);
}

void Progress::finish(const std::string& message) { print(message, true); }

}  // namespace game::cli

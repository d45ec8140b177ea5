#pragma once
// A progress line on stderr for long work. On a terminal it redraws one line (at most 10
// times a second); in a log it prints a fresh line at most every few seconds, so CI logs stay
// short. finish() always prints the last state.

#include <chrono>
#include <string>

namespace game::cli {

class Progress {
 public:
  explicit Progress(std::string label);
  // `message` is called only when a line is due.
  template <typename MessageFn>
  void update(MessageFn&& message) {
    if (due()) print(message(), false);
  }
  void finish(const std::string& message);
  double elapsed_seconds() const;

 private:
  bool due();
  void print(const std::string& message, bool final);

  std::string label_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace game::cli

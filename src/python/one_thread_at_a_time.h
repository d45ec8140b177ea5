#pragma once
// An env (or a mapping problem, with its fitness cache) is not thread-safe, and a method that
// releases the GIL (Keepaway's act, step_many, fitness) lets a second Python thread into it
// mid-call: two threads in one Box2D world abort the process. So every method that touches one
// claims it for the call, and a call that finds it claimed raises RuntimeError saying so instead
// of racing.

#include <atomic>
#include <stdexcept>
#include <string>

namespace game::python {

class OneThreadAtATime {
 public:
  // `message`: what a second thread is told.
  explicit OneThreadAtATime(std::string message) : message_(std::move(message)) {}

  // Held for the length of one call; a second claim while it is held throws.
  class Claim {
   public:
    explicit Claim(const OneThreadAtATime& owner) : busy_(owner.busy_) {
      if (busy_.exchange(true, std::memory_order_acquire)) throw std::runtime_error(owner.message_);
    }
    ~Claim() { busy_.store(false, std::memory_order_release); }
    Claim(const Claim&) = delete;
    Claim& operator=(const Claim&) = delete;

   private:
    std::atomic<bool>& busy_;
  };

  Claim claim() const { return Claim(*this); }

 private:
  std::string message_;
  mutable std::atomic<bool> busy_{false};
};

}  // namespace game::python

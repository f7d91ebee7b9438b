#include "core/beside.h"

#include <thread>

#include "core/parallel.h"

namespace cogil {
namespace {

thread_local bool on_helper = false;

// One job at a time. Never destroyed: the process may end with it waiting for work.
class Helper {
 public:
  Helper() : thread_([this] { loop(); }) {}

  bool try_start(std::function<void()>& job) {
    bool idle = false;
    if (!busy_.compare_exchange_strong(idle, true, std::memory_order_acq_rel)) return false;
    {
      const std::lock_guard lock(mutex_);
      job_ = std::move(job);
      pending_.store(true, std::memory_order_release);
    }
    ready_.notify_one();
    return true;
  }

 private:
  [[noreturn]] void loop() {
    on_helper = true;
    while (true) {
      // After a job the helper watches for the next one a while before it sleeps.
      const auto until = std::chrono::steady_clock::now() + kBesideWatch;
      while (!pending_.load(std::memory_order_acquire) &&
             std::chrono::steady_clock::now() < until) {
      }
      std::function<void()> job;
      {
        std::unique_lock lock(mutex_);
        ready_.wait(lock, [this] { return pending_.load(std::memory_order_acquire); });
        job = std::move(job_);
        job_ = nullptr;
        pending_.store(false, std::memory_order_relaxed);
      }
      job();  // it catches everything, and calls free()
      job = nullptr;
    }
  }

 public:
  void free() { busy_.store(false, std::memory_order_release); }

 private:
  std::mutex mutex_;
  std::condition_variable ready_;
  std::function<void()> job_;
  std::atomic<bool> busy_{false}, pending_{false};
  std::thread thread_;  // last: it starts once the members it uses exist
};

Helper& helper() {
  static Helper* const helper = new Helper;  // never destroyed (see Helper)
  return *helper;
}

}  // namespace

bool beside_pays() {
  return !in_sweep() && !on_helper && sweep_threads() > 1;
}

bool Offer::begun_within(std::chrono::nanoseconds patience) {
  const auto until = std::chrono::steady_clock::now() + patience;
  while (!begun()) {
    if (state_->phase.load(std::memory_order_relaxed) == kNotOffered ||
        std::chrono::steady_clock::now() > until)
      return !withdraw();
    spin_pause();
  }
  return true;
}

void Offer::wait() const {
  if (state_->phase.load(std::memory_order_acquire) != kRunning) return;
  const auto until = std::chrono::steady_clock::now() + kBesideWatch;
  while (state_->phase.load(std::memory_order_acquire) == kRunning) {
    if (std::chrono::steady_clock::now() > until) std::this_thread::yield();
    spin_pause();
  }
}

void spin_pause() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#endif
}

namespace detail {

bool try_run_on_helper(std::function<void()>& job) {
  return helper().try_start(job);
}

void helper_free() {
  helper().free();
}

}  // namespace detail
}  // namespace cogil

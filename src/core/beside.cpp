#include "core/beside.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

#include "core/parallel.h"

namespace cogil {
namespace {

thread_local bool on_helper = false;

class Helper {
 public:
  Helper() : thread_([this] { loop(); }) {}
  ~Helper() {
    {
      const std::lock_guard lock(mutex_);
      stop_ = true;
    }
    ready_.notify_one();
    thread_.join();
  }

  void push(std::function<void()> job) {
    {
      const std::lock_guard lock(mutex_);
      jobs_.push_back(std::move(job));
      queued_.fetch_add(1, std::memory_order_release);
    }
    ready_.notify_one();
  }

 private:
  void loop() {
    on_helper = true;
    std::unique_lock lock(mutex_);
    while (true) {
      if (jobs_.empty() && !stop_) {
        // After a job the helper watches for the next one a while before it sleeps.
        lock.unlock();
        const auto until = std::chrono::steady_clock::now() + kBesideWatch;
        while (queued_.load(std::memory_order_acquire) == 0 &&
               std::chrono::steady_clock::now() < until) {
        }
        lock.lock();
      }
      ready_.wait(lock, [this] { return stop_ || !jobs_.empty(); });
      if (jobs_.empty()) return;  // stopping, with nothing left to run
      std::function<void()> job = std::move(jobs_.front());
      jobs_.pop_front();
      queued_.fetch_sub(1, std::memory_order_relaxed);
      lock.unlock();
      job();
      lock.lock();
    }
  }

  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::function<void()>> jobs_;
  std::atomic<int> queued_{0};
  bool stop_ = false;
  std::thread thread_;  // last: it starts once the members it uses exist
};

}  // namespace

bool beside_pays() {
  return !in_sweep() && !on_helper && sweep_threads() > 1;
}

void run_on_helper(std::function<void()> job) {
  static Helper helper;
  helper.push(std::move(job));
}

}  // namespace cogil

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

namespace {

// The round trip of `bounces` flag hand-offs with the helper, after a few to wake it (ns); -1
// when the helper is busy. The helper may take kWakeFor to answer first (a sleeping thread on an
// idle virtual core took over 0.5 ms here); timed bounces that outlast kMeasureFor (a preempted
// thread: one core, or a loaded machine) end with a flag of -1 and count as far apart.
constexpr auto kWakeFor = std::chrono::milliseconds(50);
constexpr auto kMeasureFor = std::chrono::microseconds(500);
constexpr int kBounces = 64;
double measure_round_trip(int bounces) {
  constexpr int kWarm = 8;
  const auto flag = std::make_shared<std::atomic<int>>(0);
  const int total = kWarm + bounces;
  std::function<void()> job = [flag, total] {
    for (int i = 0; i < total; ++i) {
      int seen = 0;
      while ((seen = flag->load(std::memory_order_acquire)) != 2 * i + 1 && seen >= 0) spin_pause();
      if (seen < 0 || i + 1 == total) detail::helper_free();  // before the caller can return
      if (seen < 0) return;
      flag->store(2 * i + 2, std::memory_order_release);
    }
  };
  if (!detail::try_run_on_helper(job)) return -1;
  auto deadline = std::chrono::steady_clock::now() + kWakeFor;
  std::chrono::steady_clock::time_point start;
  for (int i = 0; i < total; ++i) {
    if (i == kWarm) {
      start = std::chrono::steady_clock::now();
      deadline = start + kMeasureFor;
    }
    flag->store(2 * i + 1, std::memory_order_release);
    while (flag->load(std::memory_order_acquire) != 2 * i + 2) {
      spin_pause();
      if (std::chrono::steady_clock::now() > deadline) {
        int expected = 2 * i + 1;  // the helper has not answered: it stops at -1
        if (flag->compare_exchange_strong(expected, -1, std::memory_order_acq_rel))
          return kHelperFarApartNs;
      }
    }
  }
  return std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start)
             .count() /
         bounces;
}

std::atomic<double> round_trip_ns{-1};
std::atomic<long long> measured_at_ns{0};  // steady clock; 0: never
std::atomic<bool> measuring{false};

}  // namespace

double measure_helper_round_trip_ns() {
  return beside_pays() ? measure_round_trip(kBounces) : -1;
}

double helper_round_trip_ns() {
  if (!beside_pays()) return -1;
  const long long now = std::chrono::duration_cast<std::chrono::nanoseconds>(
                            std::chrono::steady_clock::now().time_since_epoch())
                            .count();
  constexpr long long kRemeasureNs = 2'000'000'000;
  const long long last = measured_at_ns.load(std::memory_order_relaxed);
  bool idle = false;
  if ((last == 0 || now - last > kRemeasureNs) &&
      measuring.compare_exchange_strong(idle, true, std::memory_order_acq_rel)) {
    if (const double rt = measure_round_trip(kBounces); rt > 0) {
      round_trip_ns.store(rt, std::memory_order_relaxed);
      measured_at_ns.store(now, std::memory_order_relaxed);
    }
    measuring.store(false, std::memory_order_release);
  }
  return round_trip_ns.load(std::memory_order_relaxed);
}

bool close_beside_pays() {
  const double rt = helper_round_trip_ns();
  return rt > 0 && rt < kCloseCoresRoundTripNs;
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

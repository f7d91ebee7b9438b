// core: one piece of work run beside the caller on a helper thread kept for the whole process, so
// that two independent parts of one command (a two-goal command's arms) overlap without the cost
// of starting a thread, and the helper's thread-local caches stay warm between commands.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <type_traits>
#include <utility>
#include <variant>

namespace cogil {

// Whether beside() may hand work to the helper: not inside a sweep (its threads already fill the
// cores), not on the helper itself, and not with one core or COGIL_THREADS=1.
bool beside_pays();

// How long a thread watches for work or a result before it sleeps: a sleeping thread took 20-60
// us to wake on this project's virtual machines, as long as an arm's rehearsal.
inline constexpr std::chrono::microseconds kBesideWatch{500};

namespace detail {

// Starts `job` on the helper thread (made on first use, never destroyed) unless it is busy with
// another caller's work: false then, and `job` is left as it was. `job` must not throw, and must
// call helper_free() once it no longer needs the helper (before it publishes its result, so that
// a caller who has the result finds the helper free).
bool try_run_on_helper(std::function<void()>& job);
void helper_free();

template <typename T>
struct BesideState {
  using Value = std::conditional_t<std::is_void_v<T>, std::monostate, T>;
  std::optional<Value> value;
  std::exception_ptr error;
  std::atomic<bool> done{false};
  std::mutex mutex;
  std::condition_variable woken;
  bool sleeping = false;

  // Runs f, storing its result or exception, and destroys it; then publishes the result.
  template <typename F>
  void run(F& f) noexcept {
    compute(f);
    publish();
  }

  template <typename F>
  void compute(F& f) noexcept {
    try {
      F work = std::move(f);
      if constexpr (std::is_void_v<T>) {
        work();
        value.emplace();
      } else {
        value.emplace(work());
      }
    } catch (...) {
      error = std::current_exception();
    }
  }

  void publish() noexcept {
    done.store(true, std::memory_order_release);
    const std::lock_guard lock(mutex);
    if (sleeping) woken.notify_one();
  }

  void wait() {
    const auto until = std::chrono::steady_clock::now() + kBesideWatch;
    while (!done.load(std::memory_order_acquire))
      if (std::chrono::steady_clock::now() > until) {
        std::unique_lock lock(mutex);
        sleeping = true;
        woken.wait(lock, [this] { return done.load(std::memory_order_acquire); });
        return;
      }
  }
};

}  // namespace detail

// Work handed to beside(): running on the helper, or deferred to this thread until its result is
// asked for (and then never run if it is not). get() waits for it; so does the destructor, so
// that work on the helper never outlives what it refers to, an exception on the caller's side
// included.
template <typename T>
class Beside {
 public:
  Beside(std::shared_ptr<detail::BesideState<T>> state, std::function<T()> deferred)
      : state_(std::move(state)), deferred_(std::move(deferred)) {}
  Beside(Beside&&) noexcept = default;
  Beside& operator=(Beside&&) = delete;
  ~Beside() {
    if (state_ && !deferred_) state_->wait();
  }
  // Until the work is done (running it here if it was deferred).
  void wait() {
    if (deferred_) {
      state_->run(deferred_);
      deferred_ = nullptr;
    }
    state_->wait();
  }
  // The result, or the work's exception.
  T get() {
    wait();
    if (state_->error) std::rethrow_exception(state_->error);
    if constexpr (!std::is_void_v<T>) return std::move(*state_->value);
  }

 private:
  std::shared_ptr<detail::BesideState<T>> state_;
  std::function<T()> deferred_;
};

// f() on the helper thread when beside_pays() and the helper is free, else on this thread when
// its result is asked for. f must affect nothing but its result: it may run although no one asks.
template <typename F>
auto beside(F f) -> Beside<decltype(f())> {
  using Result = decltype(f());
  auto state = std::make_shared<detail::BesideState<Result>>();
  if (beside_pays()) {
    std::function<void()> job = [state, f]() mutable {
      state->compute(f);
      detail::helper_free();
      state->publish();
    };
    if (detail::try_run_on_helper(job)) return Beside<Result>(state, {});
  }
  return Beside<Result>(state, std::function<Result()>(std::move(f)));
}

// f() offered to the helper thread (when beside_pays() and the helper is free), for work that
// this thread does itself unless the helper begins it soon: a producer whose consumer is this
// thread (the rehearsal's walk along the path, core of issue 18's pipeline). Exactly one of the
// helper's start and withdraw() wins; a withdrawn f never runs, and the helper's late start then
// touches only the offer's shared state, so f may refer to this thread's stack (the helper still
// destroys its copy of f, which must not own what this thread frees). f must not throw.
class Offer {
 public:
  template <typename F>
  explicit Offer(F f) : state_(std::make_shared<State>()) {
    if (!beside_pays()) return;
    std::function<void()> job = [state = state_, f = std::move(f)]() mutable {
      int open = kOffered;
      if (state->phase.compare_exchange_strong(open, kRunning, std::memory_order_acq_rel)) {
        f();
        detail::helper_free();
        state->phase.store(kEnded, std::memory_order_release);
      } else {
        detail::helper_free();
      }
    };
    state_->phase.store(kOffered, std::memory_order_relaxed);
    offered_ = detail::try_run_on_helper(job);
    if (!offered_) state_->phase.store(kNotOffered, std::memory_order_relaxed);
  }
  Offer(const Offer&) = delete;
  Offer& operator=(const Offer&) = delete;
  ~Offer() {
    withdraw();  // f must not begin once this thread's stack is gone
    wait();
  }

  // The helper has begun f (it then runs to its end).
  bool begun() const { return state_->phase.load(std::memory_order_acquire) >= kRunning; }
  // True when f will never run: it was not offered, or is withdrawn now before the helper began it.
  bool withdraw() {
    int open = kOffered;
    if (state_->phase.compare_exchange_strong(open, kWithdrawn, std::memory_order_acq_rel))
      return true;
    return open == kNotOffered || open == kWithdrawn;
  }
  // Watches up to `patience` for the helper to begin f; false (f withdrawn) if it has not.
  bool begun_within(std::chrono::nanoseconds patience);
  // Until f, begun on the helper, has ended (at once otherwise: call it once f is begun or
  // withdrawn, as the destructor does).
  void wait() const;
  // The helper was free and took the offer (it then begins f or finds it withdrawn).
  bool offered() const { return offered_; }

 private:
  static constexpr int kNotOffered = -2, kWithdrawn = -1, kOffered = 0, kRunning = 1, kEnded = 2;
  struct State {
    std::atomic<int> phase{kNotOffered};
  };
  std::shared_ptr<State> state_;
  bool offered_ = false;
};

// One spin of a thread that watches a flag another core will set (the CPU's pause hint).
void spin_pause();

// The time a cache line takes to go from this thread to the helper and back (ns): the cost of
// each hand-off of work that is split finely between them. Measured by bouncing a flag with the
// helper (a few microseconds), again when the last measurement is older than two seconds (a
// virtual machine's host may move its cores); between, the last measurement. Negative when
// beside_pays() is false or the helper has never been free to measure.
double helper_round_trip_ns();
// One measurement now, uncached: -1 as above, kHelperFarApartNs when cut short (a preempted
// thread, 0.5 ms; the helper's first answer may take 50 ms to wake it).
double measure_helper_round_trip_ns();
inline constexpr double kHelperFarApartNs = 1e9;
// Where the round trip stays under this, a hand-off per few hundred nanoseconds of work pays (the
// rehearsal's walk beside its checks: on this project's two-core virtual machine, 1.5 times
// faster where its cores shared a cache, slower where they sat apart, at 400-500 ns).
inline constexpr double kCloseCoresRoundTripNs = 150;
// beside_pays(), and the helper's round trip is under kCloseCoresRoundTripNs.
bool close_beside_pays();

}  // namespace cogil

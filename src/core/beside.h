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

// Whether beside() hands work to the helper: not inside a sweep (its threads already fill the
// cores), not on the helper itself, and not with one core or COGIL_THREADS=1.
bool beside_pays();

// Queues `job` on the helper thread (started on first use). Jobs run one at a time, in order.
void run_on_helper(std::function<void()> job);

// How long a thread watches for work or a result before it sleeps: a sleeping thread takes tens
// of microseconds to wake on a virtual machine, as long as a rehearsal.
inline constexpr std::chrono::microseconds kBesideWatch{500};

namespace detail {

template <typename T>
struct BesideState {
  using Value = std::conditional_t<std::is_void_v<T>, std::monostate, T>;
  std::optional<Value> value;
  std::exception_ptr error;
  std::atomic<bool> done{false};
  std::mutex mutex;
  std::condition_variable woken;
  bool sleeping = false;

  template <typename F>
  void run(F& f) {
    try {
      if constexpr (std::is_void_v<T>) {
        f();
        value.emplace();
      } else {
        value.emplace(f());
      }
    } catch (...) {
      error = std::current_exception();
    }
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

// The result of work handed to beside(): get() waits for it. Its destructor waits too, so that
// the work never outlives what it refers to (an exception on the caller's side included).
template <typename T>
class Beside {
 public:
  explicit Beside(std::shared_ptr<detail::BesideState<T>> state) : state_(std::move(state)) {}
  Beside(Beside&&) noexcept = default;
  Beside& operator=(Beside&&) = delete;
  ~Beside() {
    if (state_) state_->wait();
  }
  // The result, or the work's exception.
  T get() {
    state_->wait();
    if (state_->error) std::rethrow_exception(state_->error);
    if constexpr (!std::is_void_v<T>) return std::move(*state_->value);
  }
  void wait() const { state_->wait(); }

 private:
  std::shared_ptr<detail::BesideState<T>> state_;
};

// f() on the helper thread when beside_pays(), else on this thread at once.
template <typename F>
auto beside(F f) -> Beside<decltype(f())> {
  using Result = decltype(f());
  auto state = std::make_shared<detail::BesideState<Result>>();
  if (beside_pays())
    run_on_helper([state, f = std::move(f)]() mutable { state->run(f); });
  else
    state->run(f);
  return Beside<Result>(state);
}

}  // namespace cogil

// core: a sweep of independent cases across the machine's cores (Experiment 3B's 128 cases, the
// 8 415 plans of Fig. 98), results in the cases' order, so a sweep reports what a loop would.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

namespace cogil {

struct SweepOptions {
  int threads = 0;                // 0: sweep_threads()
  std::string label;              // names the progress line on stderr ("3b: 40/128")
  double progress_after_s = 1.0;  // a sweep shorter than this prints nothing
  bool progress = false;          // default_sweep(): stderr is a terminal, or COGIL_PROGRESS=1
};

// COGIL_THREADS when set to a positive number, else the machine's cores.
int sweep_threads();
// Progress on stderr only where someone watches it: a terminal, or COGIL_PROGRESS=1.
SweepOptions default_sweep(std::string label);
// "label: done/total" over the line before (a carriage return); done == total ends the line.
void print_progress(const SweepOptions& options, std::size_t done, std::size_t total);
void end_progress_line();

// Whether this thread runs a sweep's cases: a sweep started there runs on this thread alone, so
// nested sweeps (a teach's DTW pairs inside an experiment's cases) do not multiply the threads.
bool in_sweep();
class SweepScope {
 public:
  SweepScope();
  ~SweepScope();
  SweepScope(const SweepScope&) = delete;
  SweepScope& operator=(const SweepScope&) = delete;

 private:
  bool outer_;
};

// f(0) ... f(n - 1), each on some thread; the first exception thrown is rethrown once all stop.
template <typename F>
auto sweep(std::size_t n, F&& f, const SweepOptions& options = {})
    -> std::vector<std::invoke_result_t<F&, std::size_t>> {
  using Result = std::invoke_result_t<F&, std::size_t>;
  std::vector<Result> results(n);
  std::atomic<std::size_t> next{0}, done{0};
  std::exception_ptr failure;
  std::mutex mutex;  // guards failure and the progress line
  const auto start = std::chrono::steady_clock::now();
  std::size_t shown = 0;  // the count on the progress line
  auto work = [&] {
    const SweepScope scope;
    for (std::size_t i = next++; i < n; i = next++) {
      try {
        results[i] = f(i);
      } catch (...) {
        const std::lock_guard lock(mutex);
        if (!failure) failure = std::current_exception();
        next = n;
      }
      const std::size_t finished = ++done;
      if (!options.progress) continue;
      const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
      if (elapsed.count() < options.progress_after_s) continue;
      const std::lock_guard lock(mutex);
      if (finished <= shown) continue;  // another thread showed a later count
      print_progress(options, finished, n);
      shown = finished;
    }
  };
  const int threads = in_sweep() ? 1 : options.threads > 0 ? options.threads : sweep_threads();
  std::vector<std::thread> pool;
  for (int t = 1; t < threads && static_cast<std::size_t>(t) < n; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (shown > 0 && shown < done) print_progress(options, done, n);
  if (shown > 0 && done < n) end_progress_line();  // after a failure
  if (failure) std::rethrow_exception(failure);
  return results;
}

}  // namespace cogil

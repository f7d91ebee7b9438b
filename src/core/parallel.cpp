#include "core/parallel.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace cogil {

int sweep_threads() {
  if (const char* env = std::getenv("COGIL_THREADS")) {
    const int n = std::atoi(env);
    if (n > 0) return n;
  }
  // Read once: hardware_concurrency() reads /sys (about 15 us), more than a rehearsal's hand-off.
  static const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  return cores;
}

namespace {
thread_local bool running_cases = false;
}  // namespace

bool in_sweep() {
  return running_cases;
}

SweepScope::SweepScope() : outer_(running_cases) {
  running_cases = true;
}

SweepScope::~SweepScope() {
  running_cases = outer_;
}

SweepOptions default_sweep(std::string label) {
  SweepOptions options;
  options.label = std::move(label);
  const char* env = std::getenv("COGIL_PROGRESS");
  options.progress = env ? std::string(env) == "1" : isatty(STDERR_FILENO) == 1;
  return options;
}

void print_progress(const SweepOptions& options, std::size_t done, std::size_t total) {
  std::fprintf(stderr, "\r%s: %zu/%zu", options.label.c_str(), done, total);
  if (done == total) std::fputc('\n', stderr);
  std::fflush(stderr);
}

void end_progress_line() {
  std::fputc('\n', stderr);
  std::fflush(stderr);
}

}  // namespace cogil

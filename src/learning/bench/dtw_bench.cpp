#include <benchmark/benchmark.h>

#include <cmath>

#include "learning/dtw.h"

namespace cogil {
namespace {

// Two 100-sample 3-D paths of the size of a hand trajectory (cm): a helix and a shifted,
// time-warped copy.
Sequence make_path(double phase, double warp) {
  Sequence p(3, 100);
  for (int i = 0; i < 100; ++i) {
    const double s = std::pow(i / 99.0, warp);
    p.col(i) << 30 * std::cos(6 * s + phase), 30 * std::sin(6 * s + phase), 40 * s;
  }
  return p;
}

void BM_DtwWindow10(benchmark::State& state) {
  const Sequence a = make_path(0, 1), b = make_path(0.3, 1.3);
  DtwWorkspace ws;
  for (auto _ : state) benchmark::DoNotOptimize(dtw(a, b, 10, &ws));
}
BENCHMARK(BM_DtwWindow10);

void BM_DtwNoWindow(benchmark::State& state) {
  const Sequence a = make_path(0, 1), b = make_path(0.3, 1.3);
  DtwWorkspace ws;
  for (auto _ : state) benchmark::DoNotOptimize(dtw(a, b, kNoWindow, &ws));
}
BENCHMARK(BM_DtwNoWindow);

}  // namespace
}  // namespace cogil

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

// Two pairs of the same sizes in dtw_two's two lanes (a teach's pairs): compare with twice
// BM_DtwNoWindow.
void BM_DtwTwoAtOnceNoWindow(benchmark::State& state) {
  const Sequence a0 = make_path(0, 1), b0 = make_path(0.3, 1.3);
  const Sequence a1 = make_path(0.1, 0.8), b1 = make_path(0.5, 1.1);
  for (auto _ : state) benchmark::DoNotOptimize(dtw_two(a0, b0, a1, b1));
}
BENCHMARK(BM_DtwTwoAtOnceNoWindow);

}  // namespace
}  // namespace cogil

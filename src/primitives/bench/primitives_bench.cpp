// Table 5's primitives: the cost of a DMP rollout and of an LWR fit.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "primitives/dmp.h"
#include "primitives/potential_field.h"

namespace cogil {
namespace {

DmpOptions with_basis(int count) {
  DmpOptions options;
  options.basis_count = count;
  return options;
}

Trajectory demo() {
  Trajectory t;
  for (int k = 0; k <= 200; ++k) {
    const double s = k / 200.0, m = s * s * s * (10 - 15 * s + 6 * s * s);
    const double bump = std::pow(std::sin(std::numbers::pi * s), 2);
    t.push_back(2.0 * s, Vec3(40, -30, 0) + m * Vec3(20, 40, 20) + Vec3(-8, 0, 12) * bump, 0);
  }
  return t;
}

// 100 steps of a 3-D DMP with 10 basis functions (issue 18: dmpbbo about 77 us Euler, 374 us RK4),
// toward a new start and goal every time (a cycle of 16), as a planner rolls a behavior out for
// every command: the sum of the responses rollout() keeps for this DMP.
void BM_DmpRollout100Steps(benchmark::State& state) {
  const Dmp dmp = learn_dmp(demo(), with_basis(10));
  RolloutSpec spec = demonstrated_spec(dmp);
  spec.dt = spec.tau / 100;
  int i = 0;
  for (auto _ : state) {
    spec.start = dmp.start + Vec3(i % 4, i % 3, -(i % 5));
    spec.goal = dmp.goal + Vec3(-(i % 7), 2 * (i % 2), i % 3);
    i = (i + 1) % 16;
    Trajectory out = rollout(dmp, spec);
    benchmark::DoNotOptimize(out.points.back());
  }
}
BENCHMARK(BM_DmpRollout100Steps)->Unit(benchmark::kMicrosecond);

// The same for a DMP rolled out for the first time: twelve DMPs in turn, more than a thread keeps
// the responses of, so every rollout steps the integrator (a_n, then c_n) and keeps the result.
void BM_DmpRollout100StepsFirstTime(benchmark::State& state) {
  std::vector<Dmp> dmps;
  for (int d = 0; d < 12; ++d) {
    dmps.push_back(learn_dmp(demo(), with_basis(10)));
    dmps.back().forcing.offsets(5, 0) += d;
  }
  RolloutSpec spec = demonstrated_spec(dmps.front());
  spec.dt = spec.tau / 100;
  std::size_t d = 0;
  for (auto _ : state) {
    Trajectory out = rollout(dmps[d], spec);
    d = (d + 1) % dmps.size();
    benchmark::DoNotOptimize(out.points.back());
  }
}
BENCHMARK(BM_DmpRollout100StepsFirstTime)->Unit(benchmark::kMicrosecond);

// The bare integration loop: integrator construction (matrix exponential) and 100 steps.
void BM_DmpIntegrate100Steps(benchmark::State& state) {
  const Dmp dmp = learn_dmp(demo(), with_basis(10));
  for (auto _ : state) {
    DmpIntegrator integrator(dmp, dmp.start, dmp.goal, dmp.tau, dmp.tau / 100);
    for (int k = 0; k < 100; ++k) integrator.step();
    benchmark::DoNotOptimize(integrator.position());
  }
}
BENCHMARK(BM_DmpIntegrate100Steps)->Unit(benchmark::kMicrosecond);

void BM_PotentialFieldDmpRollout100Steps(benchmark::State& state) {
  const Dmp dmp = learn_dmp(demo(), with_basis(10));
  RolloutSpec spec = demonstrated_spec(dmp);
  spec.dt = spec.tau / 50;  // 2 tau: 100 steps
  const BoxObstacle box{Vec3(46, -10, 22), Vec3(8, 8, 8)};
  for (auto _ : state) {
    Trajectory out = rollout_avoiding(dmp, spec, {&box, 1});
    benchmark::DoNotOptimize(out.points.back());
  }
}
BENCHMARK(BM_PotentialFieldDmpRollout100Steps)->Unit(benchmark::kMicrosecond);

// Learning: finite differences of a 201-point demonstration and the LWR fit.
void BM_LearnDmp(benchmark::State& state) {
  const Trajectory t = demo();
  for (auto _ : state)
    benchmark::DoNotOptimize(learn_dmp(t, with_basis(static_cast<int>(state.range(0)))));
}
BENCHMARK(BM_LearnDmp)->Arg(10)->Arg(30)->Unit(benchmark::kMicrosecond);

void BM_LwrFit(benchmark::State& state) {
  std::vector<double> xs;
  std::vector<Vec3> ys;
  for (int k = 0; k <= 200; ++k) {
    xs.push_back(k / 100.0);
    ys.push_back(Vec3(std::sin(xs.back()), std::cos(xs.back()), xs.back()));
  }
  Lwr model = gaussian_basis(static_cast<int>(state.range(0)), 0, 2);
  for (auto _ : state) {
    fit_lwr(model, xs, ys);
    benchmark::DoNotOptimize(model.offsets.data());
  }
}
BENCHMARK(BM_LwrFit)->Arg(10)->Arg(30)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace cogil

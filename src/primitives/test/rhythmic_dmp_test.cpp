#include "primitives/rhythmic_dmp.h"

#include <gtest/gtest.h>

#include "test_demos.h"

namespace cogil {
namespace {

using testing::cycle_demo;

// Mean time between upward crossings of the anchor on one axis (linear interpolation).
double measured_period(const Trajectory& out, int axis, double anchor) {
  std::vector<double> crossings;
  for (std::size_t i = 1; i < out.size(); ++i) {
    const double a = out.points[i - 1][axis] - anchor, b = out.points[i][axis] - anchor;
    if (a < 0 && b >= 0)
      crossings.push_back(out.times[i - 1] + (out.times[i] - out.times[i - 1]) * a / (a - b));
  }
  if (crossings.size() < 2) return 0;
  return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

TEST(RhythmicDmp, KeepsTheDemonstratedPeriod) {
  const RhythmicDmp dmp = learn_rhythmic_dmp(cycle_demo(0.8));
  RhythmicSpec spec = demonstrated_spec(dmp);
  spec.duration = 6 * spec.period;
  const Trajectory out = rollout(dmp, spec);
  for (int axis : {0, 2}) EXPECT_NEAR(measured_period(out, axis, dmp.anchor[axis]), 0.8, 0.8e-2);
}

TEST(RhythmicDmp, ReproducesTheCycleAndRepeatsIt) {
  const Trajectory demo = cycle_demo(0.8);
  const RhythmicDmp dmp = learn_rhythmic_dmp(demo);
  RhythmicSpec spec = demonstrated_spec(dmp);
  spec.duration = 4 * spec.period;
  const Trajectory out = rollout(dmp, spec);
  for (double t = 0; t <= spec.duration; t += 0.013) {
    const Vec3 expected = position_at(demo, std::fmod(t, 0.8));
    EXPECT_LT((position_at(out, t) - expected).norm(), 1.0) << "t " << t;
  }
}

TEST(RhythmicDmp, FrequencyAndAmplitudeParameters) {
  const RhythmicDmp dmp = learn_rhythmic_dmp(cycle_demo(0.8));
  RhythmicSpec spec = demonstrated_spec(dmp);
  spec.period = 0.5;
  spec.amplitude = 2.0;
  spec.anchor += Vec3(0, 10, -5);
  spec.duration = 10 * spec.period;
  const Trajectory out = rollout(dmp, spec);
  EXPECT_NEAR(measured_period(out, 2, spec.anchor.z()), 0.5, 0.5e-2);
  auto range_z = [](const Trajectory& t) {
    double lo = 1e9, hi = -1e9;
    for (const Vec3& p : t.points) lo = std::min(lo, p.z()), hi = std::max(hi, p.z());
    return std::pair(lo, hi);
  };
  const auto [demo_lo, demo_hi] = range_z(cycle_demo(0.8));
  const auto [lo, hi] = range_z(out);
  EXPECT_NEAR(hi - lo, 2.0 * (demo_hi - demo_lo), 0.5);
  EXPECT_NEAR(hi - dmp.anchor.z() - spec.anchor.z() + dmp.anchor.z(),
              2.0 * (demo_hi - dmp.anchor.z()), 0.5);
}

}  // namespace
}  // namespace cogil

// Shared smooth demonstrations for the primitives tests.
#pragma once

#include <cmath>
#include <numbers>

#include "primitives/dmp.h"

namespace cogil::testing {

// Minimum-jerk reach from a to b over `duration` with a sideways and an upward bump: smooth, 3-D,
// starting and ending at rest.
inline Trajectory reach_demo(const Vec3& a = {40, -30, 0}, const Vec3& b = {60, 10, 20},
                             double duration = 2.0, int samples = 201) {
  Trajectory demo;
  for (int k = 0; k < samples; ++k) {
    const double s = static_cast<double>(k) / (samples - 1);
    const double m = s * s * s * (10 - 15 * s + 6 * s * s);
    const double bump = std::pow(std::sin(std::numbers::pi * s), 2);
    demo.push_back(duration * s, a + m * (b - a) + Vec3(-8 * bump, 0, 12 * bump), 0.0);
  }
  return demo;
}

// One cycle of a periodic 3-D motion (a yo-yo-like bob with a sideways sway); the last point
// closes the cycle.
inline Trajectory cycle_demo(double period = 0.8, int samples = 161) {
  Trajectory demo;
  const Vec3 centre(50, 0, 10);
  for (int k = 0; k < samples; ++k) {
    const double phi = 2 * std::numbers::pi * k / (samples - 1);
    const Vec3 p = centre + Vec3(3 * std::sin(phi), 2 * std::sin(2 * phi + 0.3),
                                 10 * std::cos(phi) + 2 * std::cos(3 * phi));
    demo.push_back(period * k / (samples - 1), p, 1.0);
  }
  return demo;
}

inline DmpOptions with_basis(int count) {
  DmpOptions options;
  options.basis_count = count;
  return options;
}

// Largest distance between two trajectories compared at the same normalised time.
inline double max_gap_normalised(const Trajectory& a, const Trajectory& b, int samples = 200) {
  double gap = 0;
  for (int k = 0; k <= samples; ++k) {
    const double s = static_cast<double>(k) / samples;
    const Vec3 pa = position_at(a, a.times.front() + s * a.duration());
    const Vec3 pb = position_at(b, b.times.front() + s * b.duration());
    gap = std::max(gap, (pa - pb).norm());
  }
  return gap;
}

}  // namespace cogil::testing

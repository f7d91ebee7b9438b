// Test helper: small demonstrations written by hand, from key points (no generator involved).
#pragma once

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "core/types.h"

namespace cogil::test {

// Appends parts at 30 Hz; moves follow a smooth cosine profile. Optional jitter from a locally
// seeded engine; `grip` is the gripper state from the first sample on.
class HandMade {
 public:
  explicit HandMade(Vec3 start, double jitter = 0, std::uint64_t seed = 1, int grip = 0)
      : at_(start), grip_(grip), jitter_(jitter), rng_(seed) {
    add(0, start);
  }

  HandMade& hold(double seconds) { return move_to(at_, seconds); }
  HandMade& grip(int g) {
    grip_ = g;
    return *this;
  }
  HandMade& move_to(const Vec3& to, double seconds) {
    const Vec3 from = at_;
    const int steps = std::max(1, static_cast<int>(std::lround(seconds * 30)));
    for (int k = 1; k <= steps; ++k) {
      const double u = (1 - std::cos(std::numbers::pi * k / steps)) / 2;
      add(t_ + seconds * k / steps, from + u * (to - from));
    }
    t_ += seconds;
    at_ = to;
    return *this;
  }
  // One yo-yo throw: down by `depth` and back up along z (plus a little forward in x).
  HandMade& throw_down(double depth, double seconds) {
    const Vec3 top = at_;
    const int steps = static_cast<int>(std::lround(seconds * 30));
    for (int k = 1; k <= steps; ++k) {
      const double phase = 2 * std::numbers::pi * k / steps;
      add(t_ + seconds * k / steps,
          top + Vec3(0.15 * depth * std::sin(phase), 0, -depth * (1 - std::cos(phase)) / 2));
    }
    t_ += seconds;
    return *this;
  }

  Demonstration done(const Box& target, const Vec3& target_end, Arm arm = Arm::right) const {
    Demonstration d;
    d.teacher = "hand";
    d.arm = arm;
    d.source = "synthetic";
    d.samples = samples_;
    d.target = {target.name, target.position, target_end, target.size};
    return d;
  }
  Demonstration done(const Box& target) const { return done(target, target.position); }

 private:
  void add(double t, const Vec3& p) {
    std::normal_distribution<double> noise(0, jitter_ > 0 ? jitter_ : 1);
    Vec3 seen = p;
    if (jitter_ > 0) seen += Vec3(noise(rng_), noise(rng_), noise(rng_));
    samples_.push_back({t, seen, grip_});
  }

  Vec3 at_;
  int grip_;
  double t_ = 0;
  double jitter_;
  std::mt19937_64 rng_;
  std::vector<Sample> samples_;
};

inline Box table_box(double x, double y, Vec3 size = Vec3(18, 18, 12)) {
  return Box{"box", Vec3(x, y, -46), size, "yellow"};
}

}  // namespace cogil::test

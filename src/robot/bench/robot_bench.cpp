// Timing of the IRS kinematics: forward kinematics, the Jacobian and inverse kinematics.
#include <benchmark/benchmark.h>

#include <random>

#include "robot/kinematics.h"
#include "robot/test/robot_test_util.h"

namespace cogil {
namespace {

using test::isac;  // the bundled ISAC model, read once

std::vector<JointVector> configurations(Arm arm, int n) {
  std::mt19937 rng(1);
  const ArmModel& a = isac().arm(arm);
  std::vector<JointVector> qs(n);
  for (JointVector& q : qs) {
    q.setZero();
    for (int i = 0; i < a.dof; ++i)
      q[i] = std::uniform_real_distribution<>(a.lower[i], a.upper[i])(rng);
  }
  return qs;
}

void BM_ForwardKinematics(benchmark::State& state) {
  const auto qs = configurations(Arm::right, 256);
  KinematicsWorkspace ws;
  std::size_t i = 0;
  for (auto _ : state) {
    forward_kinematics(isac(), Arm::right, qs[i++ % qs.size()], ws);
    benchmark::DoNotOptimize(ws.tool_position);
  }
}
BENCHMARK(BM_ForwardKinematics);

void BM_Jacobian(benchmark::State& state) {
  const auto qs = configurations(Arm::right, 256);
  KinematicsWorkspace ws;
  std::size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(tool_jacobian(isac(), Arm::right, qs[i++ % qs.size()], ws));
}
BENCHMARK(BM_Jacobian);

// A push stroke of 1 cm via points, each warm-started from the previous one (the motion module's
// use).
void BM_IkWarmStartPush(benchmark::State& state) {
  KinematicsWorkspace ws;
  const ArmModel& arm = isac().arm(Arm::left);
  const JointVector start =
      inverse_kinematics(isac(), Arm::left, {Vec3(40, 40, -40)}, arm.home, ws).q;
  JointVector q = start;
  int step = 0;
  for (auto _ : state) {
    const IkResult r = inverse_kinematics(isac(), Arm::left, {Vec3(40, 40 - step, -40)}, q, ws);
    q = r.q;
    if (++step == 21) step = 0, q = start;
    benchmark::DoNotOptimize(r.q);
  }
}
BENCHMARK(BM_IkWarmStartPush);

// Push targets seeded from home: one cold solve per via point.
void BM_IkFromHome(benchmark::State& state) {
  KinematicsWorkspace ws;
  const JointVector home = isac().arm(Arm::right).home;
  const Vec3 targets[] = {{40, -25, -40}, {40, -46, -40}, {70, -25, -40}, {70, 15, -40}};
  std::size_t i = 0;
  for (auto _ : state) {
    const IkResult r = inverse_kinematics(isac(), Arm::right, {targets[i++ % 4]}, home, ws);
    benchmark::DoNotOptimize(r.q);
  }
}
BENCHMARK(BM_IkFromHome);

// Random reachable targets with a full tool axis, seeded from a random configuration.
void BM_IkRandomSeed(benchmark::State& state) {
  const auto goals = configurations(Arm::right, 256);
  const auto seeds = configurations(Arm::left, 256);  // same limits, another stream
  KinematicsWorkspace ws;
  std::vector<ToolTarget> targets;
  for (const JointVector& q : goals) {
    forward_kinematics(isac(), Arm::right, q, ws);
    targets.push_back({ws.tool_position, ws.tool_axis()});
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const IkResult r =
        inverse_kinematics(isac(), Arm::right, targets[i % 256], seeds[(i * 7) % 256], ws);
    ++i;
    benchmark::DoNotOptimize(r.q);
  }
}
BENCHMARK(BM_IkRandomSeed);

// An unreachable target: the cost of proving failure (seed, home and every restart).
void BM_IkUnreachable(benchmark::State& state) {
  KinematicsWorkspace ws;
  const JointVector home = isac().arm(Arm::left).home;
  for (auto _ : state) {
    const IkResult r = inverse_kinematics(isac(), Arm::left, {Vec3(40, 105, -40)}, home, ws);
    benchmark::DoNotOptimize(r.q);
  }
}
BENCHMARK(BM_IkUnreachable);

}  // namespace
}  // namespace cogil

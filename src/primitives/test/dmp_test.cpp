#include "primitives/dmp.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "core/error.h"
#include "test_demos.h"

namespace cogil {
namespace {

using testing::max_gap_normalised;
using testing::reach_demo;
using testing::with_basis;

Vec3 random_point(std::mt19937& rng, double range) {
  std::uniform_real_distribution<double> u(-range, range);
  return {u(rng), u(rng), u(rng)};
}

// Reference: classical RK4 on eqs 71-72 with the forcing term evaluated at every stage.
Vec3 rk4_final(const Dmp& dmp, const RolloutSpec& spec, double dt) {
  const Vec3 k = dmp.spatial_scale(spec.start, spec.goal);
  const double ab = dmp.gains.alpha_z * dmp.gains.beta_z, tau = spec.tau;
  using State = Eigen::Matrix<double, 6, 1>;
  auto deriv = [&](double t, const State& s) {
    const Vec3 f = dmp.forcing_term(t, tau, k);
    State d;
    d.head<3>() = s.tail<3>() / tau;
    d.tail<3>() = (ab * (spec.goal - s.head<3>()) - dmp.gains.alpha_z * s.tail<3>() + f) / tau;
    return d;
  };
  State s;
  s << spec.start, Vec3::Zero();
  const int steps = static_cast<int>(std::round(spec.duration / dt));
  for (int i = 0; i < steps; ++i) {
    const double t = i * dt;
    const State k1 = deriv(t, s), k2 = deriv(t + dt / 2, s + dt / 2 * k1);
    const State k3 = deriv(t + dt / 2, s + dt / 2 * k2), k4 = deriv(t + dt, s + dt * k3);
    s += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return s.head<3>();
}

TEST(Attractor, ConvergesToAnyGoalWithoutOvershoot) {
  std::mt19937 rng(7);
  const Dmp spring = attractor({}, 0.5);
  for (int trial = 0; trial < 20; ++trial) {
    RolloutSpec spec;
    spec.start = random_point(rng, 60);
    spec.goal = random_point(rng, 60);
    spec.tau = 0.5;
    spec.duration = 1.5;
    const Trajectory out = rollout(spring, spec);
    EXPECT_LT((out.points.back() - spec.goal).norm(), 1e-3);
    for (std::size_t i = 1; i < out.size(); ++i)  // critically damped: monotone on every axis
      for (int d = 0; d < 3; ++d)
        EXPECT_GE((out.points[i][d] - out.points[i - 1][d]) * (spec.goal[d] - spec.start[d]),
                  -1e-9);
  }
}

TEST(Attractor, MatchesTheClosedFormForSmallAndLargeSteps) {
  // Critically damped: y = g + (y0 - g)(1 + w t) exp(-w t), w = alpha_z / (2 tau).
  const Dmp spring = attractor({}, 0.4);
  const double w = 25.0 / (2 * 0.4);
  for (double dt : {0.001, 0.01, 0.1}) {  // the last one takes the matrix-exponential path
    RolloutSpec spec;
    spec.start = {10, -20, 5};
    spec.goal = {-5, 15, 30};
    spec.tau = 0.4;
    spec.dt = dt;
    spec.duration = 1.0;
    const Trajectory out = rollout(spring, spec);
    for (std::size_t i = 0; i < out.size(); ++i) {
      const double t = out.times[i];
      const Vec3 expected = spec.goal + (spec.start - spec.goal) * (1 + w * t) * std::exp(-w * t);
      EXPECT_LT((out.points[i] - expected).norm(), 1e-9) << "dt " << dt << " t " << t;
    }
  }
}

TEST(Attractor, RejectsUnderDampedGains) {
  EXPECT_THROW(attractor({25, 10}), InputError);
  EXPECT_THROW(attractor({-1, 0.1}), InputError);
  EXPECT_NO_THROW(attractor({40, 5}));  // over-damped
}

TEST(Dmp, ReproducesItsDemonstration) {
  const Trajectory demo = reach_demo();
  const Dmp dmp = learn_dmp(demo);
  const Trajectory out = rollout(dmp, demonstrated_spec(dmp));
  EXPECT_NEAR(out.duration(), demo.duration(), 1e-9);
  EXPECT_LT(max_gap_normalised(out, demo), 1.0);
  const Dmp fine = learn_dmp(demo, with_basis(30));
  EXPECT_LT(max_gap_normalised(rollout(fine, demonstrated_spec(fine)), demo), 0.3);
}

TEST(Dmp, ReproducesAnOutAndBackAxis) {
  // z goes up 12 cm and back: g - y0 = 0 there, which Ijspeert scaling alone would flatten.
  const Trajectory demo = reach_demo({40, -30, 0}, {60, 10, 0});
  const Dmp dmp = learn_dmp(demo, with_basis(20));
  EXPECT_EQ(dmp.amplitude.z(), 0.0);
  EXPECT_LT(max_gap_normalised(rollout(dmp, demonstrated_spec(dmp)), demo), 1.0);
}

TEST(Dmp, ConvergesToTheGoalFromAnyStart) {
  std::mt19937 rng(11);
  const Dmp dmp = learn_dmp(reach_demo());
  for (int trial = 0; trial < 20; ++trial) {
    RolloutSpec spec = demonstrated_spec(dmp);
    spec.start = random_point(rng, 60);
    spec.goal = random_point(rng, 60);
    spec.duration = 3 * spec.tau;
    const Trajectory out = rollout(dmp, spec);
    EXPECT_LT((out.points.back() - spec.goal).norm(), 0.05) << "trial " << trial;
  }
}

TEST(Dmp, TauChangesDurationNotShape) {
  const Dmp dmp = learn_dmp(reach_demo());
  RolloutSpec spec = demonstrated_spec(dmp);
  const Trajectory normal = rollout(dmp, spec);
  spec.tau *= 2.5;
  spec.dt *= 2.5;
  const Trajectory slow = rollout(dmp, spec);
  EXPECT_NEAR(slow.duration(), 2.5 * normal.duration(), 1e-9);
  EXPECT_LT(max_gap_normalised(slow, normal), 1e-9);
  spec.dt = 0.01;  // a different step: the same shape up to interpolation
  EXPECT_LT(max_gap_normalised(rollout(dmp, spec), normal), 1e-3);
}

TEST(Dmp, NewGoalGivesSmoothTrajectoryEndingThere) {
  const Trajectory demo = reach_demo();
  const Dmp dmp = learn_dmp(demo);
  RolloutSpec spec = demonstrated_spec(dmp);
  spec.goal += Vec3(-10, 15, 8);
  spec.duration = 2 * spec.tau;
  const Trajectory out = rollout(dmp, spec);
  EXPECT_LT((out.points.back() - spec.goal).norm(), 0.1);
  // Smooth: second differences stay comparable to the demonstration's (no jumps or kinks).
  auto max_accel = [](const Trajectory& t) {
    double a = 0;
    for (std::size_t i = 1; i + 1 < t.size(); ++i) {
      const double h = t.times[i + 1] - t.times[i];
      a = std::max(a, (t.points[i + 1] - 2 * t.points[i] + t.points[i - 1]).norm() / (h * h));
    }
    return a;
  };
  EXPECT_LT(max_accel(out), 2.0 * max_accel(resample_dt(demo, spec.dt)));
}

// The demonstration stretched in time and, per axis, in space about its start: the invariances
// of eqs 71-72 with Ijspeert scaling.
Trajectory scaled(const Trajectory& demo, const Vec3& start, const Vec3& k, double time) {
  Trajectory out;
  for (std::size_t i = 0; i < demo.size(); ++i)
    out.push_back(demo.times[i] * time, start + k.cwiseProduct(demo.points[i] - demo.points[0]), 0);
  return out;
}

TEST(Dmp, LearnsFromSeveralDemonstrations) {
  const Trajectory base = reach_demo();
  const std::vector<Trajectory> demos = {scaled(base, {40, -30, 0}, {1, 1, 1}, 1.0),
                                         scaled(base, {30, -20, 5}, {1.5, 0.8, 1.2}, 1.1),
                                         scaled(base, {45, -35, -5}, {0.7, 1.2, 0.9}, 0.9)};
  const Dmp dmp = learn_dmp(demos, with_basis(20));
  EXPECT_NEAR(dmp.tau, 2.0, 1e-9);
  for (const Trajectory& demo : demos) {
    RolloutSpec spec = demonstrated_spec(dmp);
    spec.start = demo.points.front();
    spec.goal = demo.points.back();
    spec.tau = demo.duration();
    const Trajectory out = rollout(dmp, spec);
    EXPECT_LT(max_gap_normalised(out, demo), 1.0);
  }
}

TEST(Dmp, RejectsBadDemonstrations) {
  EXPECT_THROW(learn_dmp(std::vector<Trajectory>{}), InputError);
  Trajectory two;
  two.push_back(0, Vec3::Zero(), 0);
  two.push_back(1, Vec3::Ones(), 0);
  EXPECT_THROW(learn_dmp(two), InputError);
  Trajectory backwards = reach_demo();
  backwards.times[5] = backwards.times[4];
  EXPECT_THROW(learn_dmp(backwards), InputError);
  EXPECT_THROW(learn_dmp(reach_demo(), with_basis(0)), InputError);
}

TEST(Dmp, ExactStepAgreesWithFineRk4) {
  const Dmp dmp = learn_dmp(reach_demo());
  RolloutSpec spec = demonstrated_spec(dmp);
  spec.goal += Vec3(5, -5, 5);
  spec.duration = spec.tau;
  const Vec3 reference = rk4_final(dmp, spec, 1e-4);
  for (double dt : {0.01, 0.001}) {
    spec.dt = dt;
    const double error = (rollout(dmp, spec).points.back() - reference).norm();
    EXPECT_LT(error, dt == 0.01 ? 1e-4 : 1e-7) << "dt " << dt;
  }
}

// The remembered transitions are those a construction gives, for each of more (gains, tau, dt)
// than the memory holds, asked for in turn and again; a step that is not positive still throws.
TEST(Dmp, CachedExactStepsEqualFreshOnes) {
  const SpringDamper gains;
  SpringState start;
  start << 1, -2, 3, 0.5, 0.25, -1;
  const Vec3 goal(10, 20, -5), f0(1, 2, 3), f1(2, 1, 0), f2(-1, 0, 4), f3(0, 3, 1);
  for (int round = 0; round < 2; ++round)
    for (int k = 0; k < 12; ++k) {
      const double tau = 0.5 + 0.25 * k, dt = 0.01 * (1 + k % 5);
      SpringState fresh = start, cached = start;
      ExactStep(gains, tau, dt).advance(fresh, goal, f0, f1, f2, f3);
      const ExactStep& remembered = ExactStep::cached(gains, tau, dt);
      EXPECT_EQ(remembered.dt(), dt);
      remembered.advance(cached, goal, f0, f1, f2, f3);
      EXPECT_EQ(cached, fresh) << "tau " << tau << " dt " << dt;
    }
  EXPECT_THROW(ExactStep::cached(gains, 1.0, 0.0), InputError);
  EXPECT_THROW(ExactStep::cached(gains, -1.0, 0.01), InputError);
}

// rollout()'s superposition against stepping the integrator from y0 toward g: random DMPs,
// starts, goals, tau and dt, each DMP rolled out toward several goals (the later ones from the
// kept responses), more DMPs than a thread keeps, and the plain attractor.
Trajectory stepped(const Dmp& dmp, const RolloutSpec& spec) {
  const double duration = spec.duration > 0 ? spec.duration : spec.tau;
  const std::size_t steps = rollout_steps(duration, spec.dt);
  DmpIntegrator integrator(dmp, spec.start, spec.goal, spec.tau, spec.dt);
  Trajectory out;
  out.push_back(0, spec.start, spec.gripper);
  for (std::size_t n = 0; n < steps; ++n) {
    integrator.step();
    out.push_back(integrator.time(), integrator.position(), spec.gripper);
  }
  return out;
}

void expect_stepped(const Dmp& dmp, const RolloutSpec& spec, const std::string& where) {
  const Trajectory fast = rollout(dmp, spec), slow = stepped(dmp, spec);
  ASSERT_EQ(fast.size(), slow.size()) << where;
  EXPECT_EQ(fast.times, slow.times) << where;
  EXPECT_EQ(fast.gripper, slow.gripper) << where;
  EXPECT_EQ(fast.points.front(), spec.start) << where;
  double worst = 0;
  for (std::size_t n = 0; n < fast.size(); ++n)
    worst = std::max(worst, (fast.points[n] - slow.points[n]).cwiseAbs().maxCoeff());
  EXPECT_LT(worst, 1e-10) << where;  // cm, on motions of up to 200 cm
}

// Toward a goal at the origin the integrator leaves the goal's term out of each step (the forced
// response that rollout() keeps): the same positions as the general step given that goal.
TEST(Dmp, AGoalAtTheOriginStepsAsTheGeneralStep) {
  std::mt19937 rng(25);
  for (int d = 0; d < 6; ++d) {
    const Dmp dmp = learn_dmp(reach_demo(), with_basis(4 + 3 * d));
    const Vec3 start = random_point(rng, 50), scale = random_point(rng, 2);
    DmpIntegrator at_origin(dmp, start, Vec3::Zero(), scale, dmp.tau, 0.01);
    DmpIntegrator general(dmp, start, Vec3::Zero(), scale, dmp.tau, 0.01);
    for (int n = 0; n < 150; ++n) {
      at_origin.step();
      general.step(Vec3::Zero());
      ASSERT_EQ(at_origin.position(), general.position()) << d << " " << n;
      ASSERT_EQ(at_origin.velocity(), general.velocity()) << d << " " << n;
    }
  }
}

TEST(Dmp, RolloutIsTheIntegratorsStepsWithinRounding) {
  std::mt19937 rng(18);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Dmp> dmps;
  for (int d = 0; d < 12; ++d) {
    Trajectory demo = reach_demo();
    const Vec3 bend = random_point(rng, 20), shift = random_point(rng, 30);
    for (std::size_t n = 0; n < demo.size(); ++n) {
      const double s = static_cast<double>(n) / static_cast<double>(demo.size() - 1);
      demo.points[n] += shift + bend * std::sin(3.14159 * s);
    }
    dmps.push_back(learn_dmp(demo, with_basis(3 + d % 20)));
  }
  for (int round = 0; round < 2; ++round)
    for (std::size_t d = 0; d < dmps.size(); ++d) {
      RolloutSpec spec = demonstrated_spec(dmps[d]);
      spec.tau = 0.3 + 2 * u(rng);
      spec.dt = round == 0 ? 0.01 : 0.002 + 0.02 * u(rng);
      for (int goal = 0; goal < 3; ++goal) {  // the second from the first's responses
        spec.start = random_point(rng, 100);
        spec.goal = random_point(rng, 100);
        spec.duration = goal == 2 ? 1.7 * spec.tau : 0;
        spec.gripper = u(rng);
        expect_stepped(dmps[d], spec,
                       "dmp " + std::to_string(d) + " goal " + std::to_string(goal) + " round " +
                           std::to_string(round));
      }
    }
  for (double tau : {0.5, 1.3}) {
    RolloutSpec spec{random_point(rng, 50), random_point(rng, 50), tau, 0.01, 1.5 * tau, 1};
    expect_stepped(attractor({}, tau), spec, "attractor");
  }
}

// A DMP changed after a rollout (new weights, the same basis and tau) is rolled out anew, not
// from what was kept for it.
TEST(Dmp, AChangedDmpIsNotRolledOutFromWhatWasKept) {
  Dmp dmp = learn_dmp(reach_demo());
  const RolloutSpec spec = demonstrated_spec(dmp);
  const Trajectory before = rollout(dmp, spec);
  dmp.forcing.offsets(4, 1) += 50;
  expect_stepped(dmp, spec, "changed weights");
  EXPECT_GT((rollout(dmp, spec).points[60] - before.points[60]).norm(), 1e-3);  // 2.5e-3 cm
  dmp.forcing.widths *= 1.5;
  expect_stepped(dmp, spec, "changed widths");
  dmp.gains.alpha_z = 30;
  expect_stepped(dmp, spec, "changed gains");
  dmp.alpha_x = 3;
  expect_stepped(dmp, spec, "changed alpha_x");
  dmp.forcing.centers[3] += 0.01;
  expect_stepped(dmp, spec, "changed centers");
}

// A rollout that throws (a step that is not positive) leaves nothing behind that a later one
// would take, and one too long to keep is the integrator's steps too.
TEST(Dmp, RolloutsAfterABadOneAndTooLongToKeepAreTheIntegrators) {
  const Dmp dmp = learn_dmp(reach_demo());
  RolloutSpec spec = demonstrated_spec(dmp);
  for (double dt : {0.0, -0.01, std::numeric_limits<double>::quiet_NaN()}) {
    RolloutSpec bad = spec;
    bad.dt = dt;
    EXPECT_THROW(rollout(dmp, bad), InputError) << dt;
  }
  expect_stepped(dmp, spec, "after the bad ones");
  spec.dt = spec.tau / 5000;  // 5000 steps, more than a thread keeps
  spec.goal += Vec3(3, -2, 1);
  expect_stepped(dmp, spec, "5000 steps");
}

}  // namespace
}  // namespace cogil

#include <gtest/gtest.h>

#include <cmath>

#include "execution/controller.h"
#include "primitives/trajectory.h"

namespace cogil {
namespace {

TEST(JointReference, PassesThroughItsKnotsAndStopsAtTheEnds) {
  JointReference ref;
  for (int k = 0; k <= 10; ++k) ref.add(0.1 * k, JointVector::Constant(std::sin(0.3 * k)));
  JointVector q, qd;
  for (int k = 0; k <= 10; ++k) {
    ref.evaluate(0.1 * k, q, qd);
    EXPECT_NEAR(q[0], std::sin(0.3 * k), 1e-12);
  }
  ref.evaluate(0, q, qd);
  EXPECT_NEAR(qd.norm(), 0, 1e-12);
  ref.evaluate(5.0, q, qd);
  EXPECT_NEAR(q[3], std::sin(3.0), 1e-12);
  EXPECT_NEAR(qd.norm(), 0, 1e-12);
  // The velocity is the derivative of the position.
  JointVector q1, q2, unused;
  for (double t : {0.13, 0.47, 0.81}) {
    ref.evaluate(t, q, qd);
    ref.evaluate(t - 1e-6, q1, unused);
    ref.evaluate(t + 1e-6, q2, unused);
    EXPECT_NEAR(qd[2], (q2[2] - q1[2]) / 2e-6, 1e-5) << "t = " << t;
  }
}

TEST(JointPid, ClampsTorqueToTheLimitAndPreloads) {
  const PidGains g = pid_gains(JointVector::Ones(), 3.0);
  EXPECT_GT(g.kp[0], 0);
  const JointVector limit = JointVector::Constant(10);
  JointPid pid(g, limit);
  const JointVector tau = pid.update(JointVector::Constant(1), JointVector::Zero(),
                                     JointVector::Zero(), JointVector::Zero(), 0.002);
  EXPECT_NEAR(tau.maxCoeff(), 10, 1e-12);
  JointPid held(g, limit);
  held.preload(JointVector::Constant(4));
  const JointVector hold = held.update(JointVector::Zero(), JointVector::Zero(),
                                       JointVector::Zero(), JointVector::Zero(), 0.002);
  EXPECT_NEAR(hold[5], 4, 1e-12);  // at rest on target: only the integral term acts
}

// The gripper's closure as Trajectory's gripper_at reads a trajectory: through the knots, linear
// between them, held at the ends; a repeated time replaces its knot.
TEST(GripperReference, FollowsItsKnotsAsGripperAtDoes) {
  Trajectory t;
  t.push_back(0.0, Vec3::Zero(), 0.0);
  t.push_back(1.0, Vec3::Zero(), 0.0);
  t.push_back(1.5, Vec3::Zero(), 1.0);
  t.push_back(3.0, Vec3::Zero(), 1.0);
  GripperReference g;
  EXPECT_TRUE(g.empty());
  EXPECT_EQ(g.at(1.0), 0.0);
  for (std::size_t k = 0; k < t.size(); ++k) g.add(t.times[k], t.gripper[k]);
  for (double s = -1; s <= 4; s += 0.05) EXPECT_NEAR(g.at(s), gripper_at(t, s), 1e-12) << s;
  g.add(3.0, 0.5);
  EXPECT_EQ(g.times().size(), 4u);
  EXPECT_EQ(g.at(10), 0.5);
}

}  // namespace
}  // namespace cogil

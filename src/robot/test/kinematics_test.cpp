#include "robot/kinematics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "core/error.h"
#include "core/files.h"
#include "core/read_file.h"
#include "robot_test_util.h"

namespace cogil {
namespace {

using test::isac;

// A configuration off the joint limits and the workspace boundary (elbow bent) whose tool point
// is in the working region in front of the body (x > 10 cm, below z = 10 cm). Contorted poses
// behind the body, with the arm raised past 150 degrees, defeat the restarts about once in 1000.
JointVector random_reachable(Arm arm, std::mt19937& rng) {
  KinematicsWorkspace ws;
  while (true) {
    const JointVector q = test::random_configuration(isac(), arm, rng, 0.05);
    if (q[2] < 0.15) continue;
    forward_kinematics(isac(), arm, q, ws);
    if (ws.tool_position.x() > 10 && ws.tool_position.z() < 10) return q;
  }
}

// The same bits (== would take -0 for +0).
template <class M>
bool same_bits(const M& a, const M& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

// The short path of a principal chain is the general chain's arithmetic: the same bits, for
// finite joint angles.
TEST(Kinematics, PrincipalChainIsTheGeneralChainBitForBit) {
  const RobotModel panda = read_robot_model(data_path("robot/dual_panda.json"));
  // ISAC with tools turned every way (three non-zero terms in each product of the tool frame).
  std::string urdf = read_file_contents(default_robot_urdf());
  const std::string flipped = "rpy=\"3.141592653589793 0 0\"";
  for (std::size_t at = urdf.find(flipped); at != std::string::npos; at = urdf.find(flipped))
    urdf.replace(at, flipped.size(), "rpy=\"0.3 0.7 -1.1\"");
  const RobotModel turned_tools = parse_robot_model(urdf, "isac with turned tools");
  ASSERT_FALSE(turned_tools.arm(Arm::right).tool.linear().isDiagonal(1e-3));
  std::mt19937 rng(77);
  int short_arms = 0;
  for (const RobotModel* model : {&isac(), &turned_tools, &panda})
    for (Arm arm : {Arm::right, Arm::left}) {
      short_arms += model->arm(arm).principal_chain;
      KinematicsWorkspace fast, general;
      for (int i = 0; i < 2000; ++i) {
        JointVector q = test::random_configuration(*model, arm, rng);
        if (i % 4 == 0) q *= 40;     // far past the limits: the sines' range reduction
        if (i % 100 == 1) q *= 1e6;  // past 1e5 rad: the C library's sine and cosine
        forward_kinematics(*model, arm, q, fast);
        forward_kinematics_general(*model, arm, q, general);
        for (int k = 0; k < model->arm(arm).dof; ++k) {
          ASSERT_TRUE(same_bits(fast.joint_positions[k], general.joint_positions[k]))
              << i << " " << k;
          ASSERT_TRUE(same_bits(fast.joint_axes[k], general.joint_axes[k])) << i << " joint " << k;
        }
        ASSERT_TRUE(same_bits(fast.tool_position, general.tool_position)) << i;
        ASSERT_TRUE(same_bits(fast.tool_rotation, general.tool_rotation)) << i;
      }
    }
  // ISAC's arms take the short path; the Panda's joint origins turn, so it takes the general one.
  EXPECT_TRUE(isac().arm(Arm::right).principal_chain && isac().arm(Arm::left).principal_chain);
  EXPECT_EQ(short_arms, 4);
}

TEST(Kinematics, IkThenFkReturnsTheTarget) {
  std::mt19937 rng(20130401);
  KinematicsWorkspace ws;
  for (Arm arm : kArms) {
    int attempts = 0;
    for (int n = 0; n < 200; ++n) {
      forward_kinematics(isac(), arm, random_reachable(arm, rng), ws);
      const ToolTarget target{ws.tool_position, ws.tool_axis()};
      const JointVector seed = test::random_configuration(isac(), arm, rng);
      const IkResult r = inverse_kinematics(isac(), arm, target, seed, ws);
      ASSERT_TRUE(r.success) << to_string(arm) << " #" << n << " error " << r.position_error;
      attempts += r.attempts;
      forward_kinematics(isac(), arm, r.q, ws);
      EXPECT_LT((ws.tool_position - target.position).norm(), 0.1);  // 1 mm
      EXPECT_LT(std::acos(std::min(1.0, ws.tool_axis().dot(target.axis))), 1e-3);
      EXPECT_TRUE(within_limits(isac(), arm, r.q));
    }
    RecordProperty(std::string(to_string(arm)) + "_attempts_per_200", attempts);
  }
}

// The reported axis error is the angle between the tool axis and the target's (atan2, or its
// series below 1e-2 rad): an attempt with no iterations reports the seed's, here tilted from the
// target's axis by angles from 1e-9 to 1.5 rad.
TEST(Kinematics, TheAxisErrorIsTheAngleToTheTargetsAxis) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> exponent(-9, std::log10(1.5));
  KinematicsWorkspace ws;
  IkOptions options;
  options.max_iterations = 0;
  options.restarts = 0;
  options.from_home = false;
  for (int n = 0; n < 400; ++n) {
    const Arm arm = n % 2 ? Arm::left : Arm::right;
    const JointVector q = random_reachable(arm, rng);
    forward_kinematics(isac(), arm, q, ws);
    const Vec3 axis = ws.tool_axis();
    const double tilt = std::pow(10.0, exponent(rng));
    const Vec3 across = axis.unitOrthogonal();
    const Vec3 wanted = (axis * std::cos(tilt) + across * std::sin(tilt)).normalized();
    const IkResult r = inverse_kinematics(isac(), arm, {ws.tool_position, wanted}, q, ws, options);
    const double expected = std::atan2(axis.cross(wanted).norm(), axis.dot(wanted));
    EXPECT_NEAR(r.axis_error, expected, 1e-15 * expected + 1e-300) << "tilt " << tilt;
    EXPECT_NEAR(r.axis_error, tilt, 1e-12 + 1e-9 * tilt);
  }
}

TEST(Kinematics, PositionOnlyIk) {
  std::mt19937 rng(7);
  KinematicsWorkspace ws;
  for (int n = 0; n < 100; ++n) {
    forward_kinematics(isac(), Arm::left, random_reachable(Arm::left, rng), ws);
    const ToolTarget target{ws.tool_position, kToolDown, false};
    const IkResult r =
        inverse_kinematics(isac(), Arm::left, target, isac().arm(Arm::left).home, ws);
    ASSERT_TRUE(r.success);
    EXPECT_LT((ws.tool_position - target.position).norm(), 0.1);
  }
}

TEST(Kinematics, JacobianMatchesCentralDifferences) {
  std::mt19937 rng(3);
  KinematicsWorkspace ws, plus, minus;
  constexpr double h = 1e-6;
  for (Arm arm : kArms) {
    for (int n = 0; n < 50; ++n) {
      const JointVector q = test::random_configuration(isac(), arm, rng);
      const ArmJacobian j = tool_jacobian(isac(), arm, q, ws);
      ArmJacobian numeric = ArmJacobian::Zero();
      for (int k = 0; k < isac().arm(arm).dof; ++k) {
        const JointVector dq = h * JointVector::Unit(k);
        forward_kinematics(isac(), arm, q + dq, plus);
        forward_kinematics(isac(), arm, q - dq, minus);
        numeric.block<3, 1>(0, k) = (plus.tool_position - minus.tool_position) / (2 * h);
        const Eigen::AngleAxisd turn(plus.tool_rotation * minus.tool_rotation.transpose());
        numeric.block<3, 1>(3, k) = turn.angle() * turn.axis() / (2 * h);
      }
      EXPECT_LT((j - numeric).cwiseAbs().maxCoeff(), 1e-5)
          << to_string(arm) << " q = " << q.transpose() << "\nanalytic - numeric:\n"
          << j - numeric;
    }
  }
}

TEST(Kinematics, IkRespectsJointLimitsEverywhere) {
  KinematicsWorkspace ws;
  int reached = 0, total = 0;
  for (double x = -40; x <= 100; x += 20) {
    for (double y = -100; y <= 100; y += 25) {
      for (double z = -80; z <= 40; z += 30) {
        const ToolTarget target{Vec3(x, y, z)};
        const IkResult r =
            inverse_kinematics(isac(), Arm::right, target, isac().arm(Arm::right).home, ws);
        ++total;
        ASSERT_TRUE(within_limits(isac(), Arm::right, r.q)) << target.position.transpose();
        if (!r.success) continue;
        ++reached;
        EXPECT_LT((ws.tool_position - target.position).norm(), 0.1);
      }
    }
  }
  EXPECT_GT(reached, 0);
  EXPECT_LT(reached, total);
}

TEST(Kinematics, ArmsAreMirrorImages) {
  std::mt19937 rng(11);
  const Eigen::Matrix3d m = test::mirror_y();
  KinematicsWorkspace right, left;
  EXPECT_EQ(isac().arm(Arm::right).lower, isac().arm(Arm::left).lower);
  EXPECT_EQ(isac().arm(Arm::right).upper, isac().arm(Arm::left).upper);
  for (int n = 0; n < 50; ++n) {
    // The left arm's axes are the right's mirrored (a -> -M a), so the mirrored q is q itself.
    const JointVector q = test::random_configuration(isac(), Arm::right, rng);
    forward_kinematics(isac(), Arm::right, q, right);
    forward_kinematics(isac(), Arm::left, q, left);
    for (int k = 0; k < isac().arm(Arm::right).dof; ++k) {
      EXPECT_LT((left.joint_positions[k] - m * right.joint_positions[k]).norm(), 1e-9)
          << "P" << k + 1;
    }
    EXPECT_LT((left.tool_position - m * right.tool_position).norm(), 1e-9);
    EXPECT_LT((left.tool_rotation - m * right.tool_rotation * m).norm(), 1e-12);
  }
}

TEST(Kinematics, HomeHasTheHandsInFrontAboveTheTable) {
  KinematicsWorkspace ws;
  for (Arm arm : kArms) {
    const JointVector& home = isac().arm(arm).home;
    EXPECT_TRUE(within_limits(isac(), arm, home));
    forward_kinematics(isac(), arm, home, ws);
    EXPECT_GT(ws.tool_position.x(), 20);
    EXPECT_GT(ws.tool_position.z(), -46 + 12 + 10);  // 10 cm above an 18x18x12 box
    EXPECT_GT(ws.tool_axis().dot(kToolDown), std::cos(1e-3)) << ws.tool_axis().transpose();
    EXPECT_LT((ws.tool_position.head<2>() - isac().arm(arm).shoulder.head<2>()).norm(), 40);
  }
}

TEST(Kinematics, WarmStartFollowsAPushContinuously) {
  KinematicsWorkspace ws;
  const Arm arm = Arm::left;
  IkResult r = inverse_kinematics(isac(), arm, {Vec3(40, 40, -40)}, isac().arm(arm).home, ws);
  ASSERT_TRUE(r.success);
  const IkResult again = inverse_kinematics(isac(), arm, {Vec3(40, 40, -40)}, r.q, ws);
  EXPECT_EQ(again.attempts, 1);
  EXPECT_EQ(again.iterations, 0);
  for (double y = 39; y >= 19; y -= 1) {  // 1 cm via points toward -y
    const JointVector previous = r.q;
    r = inverse_kinematics(isac(), arm, {Vec3(40, y, -40)}, previous, ws);
    ASSERT_TRUE(r.success) << y;
    EXPECT_EQ(r.attempts, 1) << y;
    EXPECT_LT((r.q - previous).cwiseAbs().maxCoeff(), 0.1) << y;
  }
}

// Along a path of 1 cm via points, each solved from the last, a first damping of 1e-4 (the
// rehearsal's) reaches as many targets with the hand down as 1e-2 does, each to the rehearsal's
// tolerance, and where both reach a whole path it takes fewer iterations.
TEST(Kinematics, LightDampingFromAWarmSeedConvergesInFewerIterations) {
  std::mt19937 rng(76);
  int iterations[2] = {0, 0}, reached[2] = {0, 0}, paths = 0;
  for (int path = 0; path < 40; ++path) {
    const Arm arm = path % 2 ? Arm::left : Arm::right;
    KinematicsWorkspace ws;
    forward_kinematics(isac(), arm, random_reachable(arm, rng), ws);
    const Vec3 start = ws.tool_position;
    std::uniform_real_distribution<double> u(-1, 1);
    const Vec3 heading = Vec3(u(rng), u(rng), u(rng)).normalized();
    int counted[2] = {0, 0};
    bool whole[2] = {true, true};
    for (int light = 0; light < 2; ++light) {
      IkOptions options;
      options.restarts = 0;
      options.position_tolerance = 0.02;  // the rehearsal's
      options.damping = light ? 1e-4 : 1e-2;
      IkResult r = inverse_kinematics(isac(), arm, {start}, isac().arm(arm).home, ws);
      whole[light] = r.success;
      for (int k = 1; k <= 15 && whole[light]; ++k) {
        const Vec3 target = start + k * heading;
        r = inverse_kinematics(isac(), arm, {target}, r.q, ws, options);
        whole[light] = r.success;
        if (!r.success) break;
        ++reached[light];
        forward_kinematics(isac(), arm, r.q, ws);
        EXPECT_LT((ws.tool_position - target).norm(), options.position_tolerance);
        counted[light] += r.iterations;
      }
    }
    if (!whole[0] || !whole[1]) continue;
    ++paths;
    iterations[0] += counted[0];
    iterations[1] += counted[1];
  }
  EXPECT_GE(reached[1], reached[0]);
  EXPECT_GE(paths, 10);
  EXPECT_LT(iterations[1], iterations[0]);
  std::cout << reached[0] << " and " << reached[1] << " via points reached at 1e-2 and 1e-4; "
            << paths << " whole paths of 15: " << iterations[0] << " and " << iterations[1]
            << " iterations\n";
  KinematicsWorkspace ws;
  for (double bad : {0.0, -1e-4, std::numeric_limits<double>::quiet_NaN()}) {
    IkOptions options;
    options.damping = bad;
    EXPECT_THROW(inverse_kinematics(isac(), Arm::right, {Vec3(40, -30, -40)},
                                    isac().arm(Arm::right).home, ws, options),
                 InputError)
        << bad;
  }
}

// The rehearsal's run of misses (a push carried on past the reach): each via point, a cm further
// out, solved from the last one's closest pose without the attempt from home, lands where the
// better of that attempt and the one from home lands, for ISAC's six joints (the answer from home
// alone was within 1e-3 rad of the seed's for 92 % of these misses when measured, and lost to it
// in about half). Without it, a miss is one attempt, and it ends once its cost stops falling:
// fewer iterations on average than the five stalled steps that alone ended it before (measured:
// 3.5 a miss, 5.3 before).
TEST(Kinematics, AMissLosesLittleWithoutTheAttemptFromHome) {
  std::mt19937 rng(74);
  int misses = 0, same = 0, iterations = 0;
  double worst = 0;
  for (int path = 0; path < 40; ++path) {
    const Arm arm = path % 2 ? Arm::left : Arm::right;
    KinematicsWorkspace ws;
    forward_kinematics(isac(), arm, isac().arm(arm).home, ws);
    const Vec3 shoulder = ws.joint_positions[1];
    forward_kinematics(isac(), arm, random_reachable(arm, rng), ws);
    const Vec3 out = (ws.tool_position - shoulder).normalized();
    IkOptions options;
    options.restarts = 0;
    options.position_tolerance = 0.02;
    options.damping = 1e-4;
    IkResult r = inverse_kinematics(isac(), arm, {ws.tool_position}, isac().arm(arm).home, ws);
    for (int k = 1; k <= 60; ++k) {
      const Vec3 target = ws.tool_position + out;
      options.from_home = true;
      const IkResult from_home = inverse_kinematics(isac(), arm, {target}, r.q, ws, options);
      options.from_home = false;
      r = inverse_kinematics(isac(), arm, {target}, r.q, ws, options);
      if (r.success) continue;
      iterations += r.iterations;
      EXPECT_EQ(r.attempts, 1);
      EXPECT_EQ(from_home.attempts, 2);
      ++misses;
      const double apart = (r.q - from_home.q).cwiseAbs().maxCoeff();
      worst = std::max(worst, apart);
      if (apart < 1e-3) ++same;
      EXPECT_LE(r.position_error, from_home.position_error + 0.01);
    }
  }
  EXPECT_GE(misses, 100);
  EXPECT_GE(same, misses * 95 / 100);
  EXPECT_LT(iterations, 4 * misses);
  std::cout << same << " of " << misses << " misses within 1e-3 rad of the answer with home "
            << "(at most " << worst << " rad apart), " << iterations << " iterations\n";
}

TEST(Kinematics, RejectsNonFiniteTargets) {
  KinematicsWorkspace ws;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const JointVector home = isac().arm(Arm::right).home;
  EXPECT_THROW(inverse_kinematics(isac(), Arm::right, {Vec3(nan, 0, 0)}, home, ws), InputError);
  EXPECT_THROW(inverse_kinematics(isac(), Arm::right, {Vec3(40, 0, -40), Vec3(0, 0, 2)}, home, ws),
               InputError);
}

// sin_cos against the C library, in ulps of 1 (the error that matters to positions): random
// angles over the joints' range and far beyond, and angles next to every multiple of pi/2 up to
// 1e3, where the reduction cancels most.
TEST(SinCos, AgreesWithTheCLibraryToTwoUlp) {
  std::mt19937 rng(3);
  std::vector<double> angles = {
      0.0,  -0.0, 1e-300, std::numbers::pi / 4, -std::numbers::pi / 4, std::numbers::pi, 1e5,
      -1e5, 2e5,  1e300};
  for (double range : {1.0, 10.0, 1e3, 1e5}) {
    std::uniform_real_distribution<double> angle(-range, range);
    for (int i = 0; i < 100000; ++i) angles.push_back(angle(rng));
  }
  for (int k = -637; k <= 637; ++k)
    for (double d : {-1e-9, -1e-15, 0.0, 1e-15, 1e-9})
      angles.push_back(k * std::numbers::pi / 2 + d);
  const double ulp = std::numeric_limits<double>::epsilon();
  double worst = 0;
  for (double a : angles) {
    double s = 0, c = 0;
    sin_cos(a, s, c);
    worst = std::max({worst, std::abs(s - std::sin(a)), std::abs(c - std::cos(a))});
    ASSERT_LE(std::abs(s - std::sin(a)), 2 * ulp) << a;
    ASSERT_LE(std::abs(c - std::cos(a)), 2 * ulp) << a;
  }
  RecordProperty("worst_ulp", std::to_string(worst / ulp));
  double s = 0, c = 0;
  sin_cos(std::numeric_limits<double>::quiet_NaN(), s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
}

}  // namespace
}  // namespace cogil

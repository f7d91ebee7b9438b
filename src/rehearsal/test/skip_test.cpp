// The swept samples the rehearsal leaves out (RehearsalOptions::skip_clear_samples) change nothing:
// random motions in random scenes give the same rehearsal, field for field, with and without. The
// same cases bound what the iterations left out within a run of misses change.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "core/files.h"
#include "rehearsal/collision.h"
#include "rehearsal/rehearsal.h"
#include "robot/test/robot_test_util.h"

namespace cogil {
namespace {

struct RandomCase {
  Scene scene;
  Box target;
  std::vector<BehaviorMotion> motion;
  RehearsalOptions options;
};

// The left hand at home, which the right arm's motions sometimes head for.
Vec3 left_hand_at_home() {
  KinematicsWorkspace ws;
  forward_kinematics(test::isac(), Arm::left, test::isac().arm(Arm::left).home, ws);
  return ws.tool_position;
}

RandomCase random_case(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0, 1);
  const auto in = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  RandomCase c;
  c.scene.table_z = -46;
  const int obstacles = static_cast<int>(rng() % 4);
  for (int i = 0; i < obstacles; ++i)
    c.scene.obstacles.push_back({"obstacle " + std::to_string(i),
                                 Vec3(in(25, 65), in(-65, 25), -46),
                                 Vec3(in(2, 20), in(2, 20), in(5, 40)), "blue"});
  c.target = {"box", Vec3(in(30, 60), in(-55, 10), -46), Vec3(18, 18, 12), "yellow"};
  Vec3 at(in(35, 55), in(-45, -15), in(-40, -10));
  const int behaviors = 1 + static_cast<int>(rng() % 3);
  for (int b = 0; b < behaviors; ++b) {
    BehaviorMotion m;
    m.behavior = "behavior " + std::to_string(b);
    const Vec3 to = rng() % 4 == 0 ? left_hand_at_home() + Vec3(in(-15, 15), in(-20, 5), in(-5, 15))
                                   : at + Vec3(in(-25, 25), in(-25, 25), in(-20, 15));
    const int points = 2 + static_cast<int>(rng() % 20);
    for (int i = 0; i < points; ++i) {
      const double s = static_cast<double>(i) / (points - 1);
      m.trajectory.push_back(s, at + (to - at) * (s * s * (3 - 2 * s)), 0);
    }
    const unsigned kind = rng() % 5;
    m.pushes_target = kind == 0;
    m.push_direction = (to - at).normalized();
    m.touches_target = kind == 1;
    m.holds_target = kind == 2;
    c.motion.push_back(m);
    at = to;
  }
  c.options.check_idle_arm = rng() % 2 == 0;
  c.options.obstacle_margin = in(0, 3);
  c.options.reach_tolerance = rng() % 3 == 0 ? 1e3 : 1.0;  // sometimes on past a missed point
  return c;
}

// Rehearses `c` with and without leaving out clear samples and expects the same rehearsal,
// field for field; returns the verdict and both counts of checks.
struct SkipOutcome {
  Verdict verdict;
  int checks_with, checks_without;
};

SkipOutcome same_either_way(const RobotModel& model, Arm arm, RandomCase& c) {
  c.options.skip_clear_samples = true;
  const Rehearsal with = rehearse(model, arm, c.motion, c.scene, c.target, c.options);
  c.options.skip_clear_samples = false;
  const Rehearsal without = rehearse(model, arm, c.motion, c.scene, c.target, c.options);
  EXPECT_EQ(with.verdict, without.verdict);
  EXPECT_EQ(with.via_point, without.via_point);
  EXPECT_EQ(with.behavior, without.behavior);
  EXPECT_EQ(with.link, without.link);
  EXPECT_EQ(with.obstacle, without.obstacle);
  EXPECT_EQ(with.largest_miss, without.largest_miss);
  EXPECT_EQ(with.target_displacement, without.target_displacement);
  EXPECT_EQ(with.joint_path, without.joint_path);  // bit for bit: Eigen's == on each
  EXPECT_LE(with.checks, without.checks);
  return {with.verdict, with.checks, without.checks};
}

TEST(RehearsalSkip, LeavingOutClearSamplesChangesNoRehearsal) {
  std::mt19937 rng(20261218);
  std::map<Verdict, int> verdicts;
  long checks_with = 0, checks_without = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    RandomCase c = random_case(rng);
    const Arm arm = trial % 2 == 0 ? Arm::right : Arm::left;
    if (arm == Arm::left) {  // mirrored into the left arm's side
      for (Box& o : c.scene.obstacles) o.position.y() *= -1;
      c.target.position.y() *= -1;
      for (BehaviorMotion& m : c.motion) {
        for (Vec3& p : m.trajectory.points) p.y() *= -1;
        m.push_direction.y() *= -1;
      }
    }
    SCOPED_TRACE("trial " + std::to_string(trial));
    const SkipOutcome o = same_either_way(test::isac(), arm, c);
    ++verdicts[o.verdict];
    checks_with += o.checks_with;
    checks_without += o.checks_without;
  }
  // The cases reach every kind of outcome, and the samples left out are a real share.
  EXPECT_GT(verdicts[Verdict::ok], 50);
  EXPECT_GT(verdicts[Verdict::collision_obstacle], 50);
  EXPECT_GT(verdicts[Verdict::collision_object], 10);
  EXPECT_GT(verdicts[Verdict::collision_arm], 10);
  EXPECT_GT(verdicts[Verdict::unreachable] + verdicts[Verdict::out_of_workspace], 50);
  EXPECT_LT(checks_with, 0.9 * checks_without) << checks_with << " of " << checks_without;
  std::cout << "checks " << checks_with << " of " << checks_without << "; verdicts";
  for (const auto& [v, n] : verdicts) std::cout << " " << to_string(v) << " " << n;
  std::cout << "\n";
}

// The same on a redundant arm whose joint origins turn (two Pandas: seven joints, the general
// forward kinematics), with the capsules its description gives.
TEST(RehearsalSkip, LeavingOutClearSamplesChangesNoRehearsalOfTheRedundantPandas) {
  const RobotModel panda = read_robot_model(data_path("robot/dual_panda.json"));
  std::mt19937 rng(7);
  long checks_with = 0, checks_without = 0;
  int ok = 0;
  for (int trial = 0; trial < 300; ++trial) {
    RandomCase c = random_case(rng);
    const Arm arm = trial % 2 == 0 ? Arm::right : Arm::left;
    SCOPED_TRACE("trial " + std::to_string(trial));
    const SkipOutcome o = same_either_way(panda, arm, c);
    ok += o.verdict == Verdict::ok;
    checks_with += o.checks_with;
    checks_without += o.checks_without;
  }
  EXPECT_GT(ok, 10);
  EXPECT_LT(checks_with, checks_without);
  std::cout << "Panda: checks " << checks_with << " of " << checks_without << ", ok " << ok << "\n";
}

// Eq 76 stopped at its first step under RehearsalOptions::stalled_gain_within_misses within a
// six-joint arm's run of misses, against five steps under 0.1 %: over the random cases (a third of
// them going on past missed via points), the verdicts are the same; where they fail moves by a via
// point or two in a few; the paths, the misses and the pushed target are the same within the
// tolerances of eq 76 and of the 3B reference where every miss is within 5 cm of reach. Farther
// out the cost is flat about the closest pose, and where each attempt stops along it differs.
TEST(RehearsalSkip, FewerIterationsWithinARunOfMissesChangeNoVerdict) {
  std::mt19937 rng(20261225);
  int misses = 0, moved = 0, worst_moved = 0, far = 0;
  double worst_miss = 0, worst_joint = 0, worst_push = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    RandomCase c = random_case(rng);
    const Arm arm = trial % 2 == 0 ? Arm::right : Arm::left;
    SCOPED_TRACE("trial " + std::to_string(trial));
    const Rehearsal fewer = rehearse(test::isac(), arm, c.motion, c.scene, c.target, c.options);
    c.options.stalled_gain_within_misses = c.options.ik.stalled_gain;
    c.options.stalled_steps_within_misses = c.options.ik.stalled_steps;
    const Rehearsal full = rehearse(test::isac(), arm, c.motion, c.scene, c.target, c.options);
    EXPECT_EQ(fewer.verdict, full.verdict);
    misses += full.largest_miss > 0;
    moved += fewer.via_point != full.via_point;
    worst_moved = std::max(worst_moved, std::abs(fewer.via_point - full.via_point));
    if (full.largest_miss > 5 || fewer.via_point != full.via_point) {
      far += full.largest_miss > 5;
      continue;
    }
    EXPECT_EQ(fewer.link, full.link);
    EXPECT_EQ(fewer.obstacle, full.obstacle);
    ASSERT_EQ(fewer.joint_path.size(), full.joint_path.size());
    for (std::size_t k = 0; k < full.joint_path.size(); ++k)
      worst_joint =
          std::max(worst_joint, (fewer.joint_path[k] - full.joint_path[k]).cwiseAbs().maxCoeff());
    worst_miss = std::max(worst_miss, std::abs(fewer.largest_miss - full.largest_miss));
    worst_push =
        std::max(worst_push, (fewer.target_displacement - full.target_displacement).norm());
  }
  EXPECT_GT(misses, 100);
  EXPECT_LE(moved, 30);
  EXPECT_LE(worst_moved, 3);
  EXPECT_LT(worst_joint, 1e-2);  // the reference test's tolerance for refused paths
  EXPECT_LT(worst_miss, 0.02);   // eq 76's own position tolerance
  EXPECT_LT(worst_push, 1e-2);
  std::cout << misses << " cases with misses, " << far << " of them beyond 5 cm; the failing via "
            << "point moved in " << moved << " by up to " << worst_moved << "; within 5 cm: joints "
            << worst_joint << " rad, largest miss " << worst_miss << " cm, pushed target "
            << worst_push << " cm\n";
}

// sweep_bend bounds how far a link leaves the chord between its two positions: along random
// joint-space motions, small and large, of ISAC's arms and the Pandas' (whose origins turn), every
// link's ends at every fraction of the motion lie within the bound of the chord's point there.
TEST(RehearsalSkip, ALinkLeavesItsChordByNoMoreThanTheBend) {
  const RobotModel panda = read_robot_model(data_path("robot/dual_panda.json"));
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0, 1);
  Scene scene;
  const Box target{"box", Vec3(50, 0, -40), Vec3(10, 10, 10), "yellow"};
  const RehearsalOptions options;
  int bounded = 0;
  double tightest = 1e9;  // the smallest bound's slack over the largest deviation, at > 0.1 cm
  for (const RobotModel* model : {&test::isac(), &panda}) {
    for (const Arm arm : {Arm::right, Arm::left}) {
      const ArmModel& a = model->arm(arm);
      CollisionChecker checker(*model, arm, scene, target, options);
      KinematicsWorkspace ws;
      for (int trial = 0; trial < 200; ++trial) {
        const double span = trial % 2 ? 0.05 : 0.6;  // rad: a via step, a wide swing
        JointVector q0 = JointVector::Zero(), q1 = JointVector::Zero();
        for (int i = 0; i < a.dof; ++i) {
          q0[i] = a.lower[i] + unit(rng) * (a.upper[i] - a.lower[i]);
          q1[i] = q0[i] + span * (2 * unit(rng) - 1);
        }
        const LinkDistances bend = checker.sweep_bend(q1 - q0);
        forward_kinematics(*model, arm, q0, ws);
        const ArmCapsules c0 = link_capsules(a, ws);
        forward_kinematics(*model, arm, q1, ws);
        const ArmCapsules c1 = link_capsules(a, ws);
        for (int s = 1; s < 10; ++s) {
          const double t = s / 10.0;
          forward_kinematics(*model, arm, q0 + (q1 - q0) * t, ws);
          const ArmCapsules ct = link_capsules(a, ws);
          for (std::size_t l = 0; l < ct.size(); ++l) {
            if (std::isinf(bend[l])) continue;
            const double off = std::max((ct[l].a - (c0[l].a + (c1[l].a - c0[l].a) * t)).norm(),
                                        (ct[l].b - (c0[l].b + (c1[l].b - c0[l].b) * t)).norm());
            EXPECT_LE(off, bend[l] + 1e-9) << ct[l].link << " trial " << trial;
            ++bounded;
            if (off > 0.1) tightest = std::min(tightest, bend[l] / off);
          }
        }
      }
    }
  }
  EXPECT_GT(bounded, 10000);
  std::cout << "bend bounds " << bounded << " link positions; at least " << tightest
            << " times the deviation\n";
}

}  // namespace
}  // namespace cogil

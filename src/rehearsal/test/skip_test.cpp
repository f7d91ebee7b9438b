// The swept samples the rehearsal leaves out (RehearsalOptions::skip_clear_samples) change nothing:
// random motions in random scenes give the same rehearsal, field for field, with and without.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <thread>

#include "core/files.h"
#include "core/parallel.h"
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

// The case mirrored into the left arm's side.
void mirror_to_left(RandomCase& c) {
  for (Box& o : c.scene.obstacles) o.position.y() *= -1;
  c.target.position.y() *= -1;
  for (BehaviorMotion& m : c.motion) {
    for (Vec3& p : m.trajectory.points) p.y() *= -1;
    m.push_direction.y() *= -1;
  }
}

void expect_same(const Rehearsal& x, const Rehearsal& y) {
  EXPECT_EQ(x.verdict, y.verdict);
  EXPECT_EQ(x.via_point, y.via_point);
  EXPECT_EQ(x.behavior, y.behavior);
  EXPECT_EQ(x.link, y.link);
  EXPECT_EQ(x.obstacle, y.obstacle);
  EXPECT_EQ(x.largest_miss, y.largest_miss);
  EXPECT_EQ(x.target_displacement, y.target_displacement);
  EXPECT_EQ(x.joint_path, y.joint_path);  // bit for bit: Eigen's == on each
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
  expect_same(with, without);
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
    if (arm == Arm::left) mirror_to_left(c);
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

// Eq 76 walked along the path on the helper thread while this one checks the poses
// (RehearsalOptions::beside) gives the rehearsal of the two in turn, field for field and bit for
// bit, in random cases that end at every kind of via point: where the checks fail and the walk
// has gone on ahead, where the walk ends first, and at the end of the motion. On ISAC and on the
// redundant Pandas. A case is rehearsed again (up to 20 times, 0.2 ms apart) while the helper did
// not take the walk in time (5 us), so that the comparison is of the walk beside; on a loaded
// machine it misses that often (at ten tries back to back, 154 of 800 cases once missed every
// try, while other tests ran on both cores).
TEST(RehearsalBeside, TheWalkBesideTheChecksGivesTheRehearsalInTurn) {
  if (sweep_threads() < 2) GTEST_SKIP() << "one thread: the walk is never beside";
  const RobotModel panda = read_robot_model(data_path("robot/dual_panda.json"));
  std::mt19937 rng(20261225);
  std::map<Verdict, int> verdicts;
  int beside = 0, trials = 0;
  for (const RobotModel* model : {&test::isac(), &panda}) {
    for (int trial = 0; trial < 400; ++trial, ++trials) {
      RandomCase c = random_case(rng);
      const Arm arm = trial % 2 == 0 ? Arm::right : Arm::left;
      if (arm == Arm::left) mirror_to_left(c);
      SCOPED_TRACE("trial " + std::to_string(trial));
      c.options.beside = RehearsalOptions::Beside::never;
      const Rehearsal in_turn = rehearse(*model, arm, c.motion, c.scene, c.target, c.options);
      EXPECT_FALSE(in_turn.beside);
      c.options.beside = RehearsalOptions::Beside::always;
      Rehearsal walked;
      for (int attempt = 0; attempt < 20 && !walked.beside; ++attempt) {
        if (attempt > 0)  // a preempted helper: give it the time to come back
          std::this_thread::sleep_for(std::chrono::microseconds(200));
        walked = rehearse(*model, arm, c.motion, c.scene, c.target, c.options);
      }
      expect_same(walked, in_turn);
      EXPECT_EQ(walked.checks, in_turn.checks);
      beside += walked.beside;
      ++verdicts[in_turn.verdict];
    }
  }
  EXPECT_GT(beside, trials / 10);
  EXPECT_GT(verdicts[Verdict::ok], 50);
  EXPECT_GT(verdicts[Verdict::collision_obstacle], 50);
  EXPECT_GT(verdicts[Verdict::collision_object], 10);
  EXPECT_GT(verdicts[Verdict::collision_arm], 10);
  EXPECT_GT(verdicts[Verdict::unreachable], 50);
  EXPECT_GT(verdicts[Verdict::out_of_workspace], 50);
  std::cout << beside << " of " << trials << " walked beside; verdicts";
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

// sweep_bend bounds how far a link leaves the chord between its two positions: along random
// joint-space motions of ISAC's arms and the Pandas' (whose origins turn), every link's ends at
// every tenth of the motion lie within the bound of the chord's point there. Random motions of all
// joints at once (a via step and a wide swing), where the bound is loose, and swings of one joint
// by 0.6 rad, where it comes within a small factor of the arc's own bulge (r theta^2 / 8 against
// rho theta^2 / 4): a bound too small by a factor of three fails.
TEST(RehearsalSkip, ALinkLeavesItsChordByNoMoreThanTheBend) {
  const RobotModel panda = read_robot_model(data_path("robot/dual_panda.json"));
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0, 1);
  Scene scene;
  const Box target{"box", Vec3(50, 0, -40), Vec3(10, 10, 10), "yellow"};
  const RehearsalOptions options;
  int bounded = 0;
  double tightest[2] = {1e9, 1e9};  // the least bound over deviation (> 0.1 cm): all, one joint
  for (const RobotModel* model : {&test::isac(), &panda}) {
    for (const Arm arm : {Arm::right, Arm::left}) {
      const ArmModel& a = model->arm(arm);
      CollisionChecker checker(*model, arm, scene, target, options);
      KinematicsWorkspace ws;
      for (int trial = 0; trial < 300; ++trial) {
        const int kind = trial % 3;  // all joints by 0.05 or 0.6 rad, or one joint by 0.6 rad
        JointVector q0 = JointVector::Zero(), q1 = JointVector::Zero();
        for (int i = 0; i < a.dof; ++i) q0[i] = a.lower[i] + unit(rng) * (a.upper[i] - a.lower[i]);
        q1 = q0;
        if (kind < 2) {
          for (int i = 0; i < a.dof; ++i) q1[i] += (kind ? 0.6 : 0.05) * (2 * unit(rng) - 1);
        } else {
          q1[static_cast<int>(rng() % a.dof)] += 0.6;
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
            double& least = tightest[kind == 2];
            if (off > 0.1) least = std::min(least, bend[l] / off);
          }
        }
      }
    }
  }
  EXPECT_GT(bounded, 15000);
  EXPECT_LT(tightest[1], 3.0);
  std::cout << "bend bounds " << bounded << " link positions; at least " << tightest[0]
            << " times the deviation, " << tightest[1] << " for one joint's swing\n";
}

// Where a swing's arc bulges past the box of the link's two ends, the swept test needs the bend:
// one of ISAC's joints swings the hand by 0.6 rad, and a thin obstacle stands where the arc's
// middle leaves that box. The middle configuration hits it, and swept_clear clears the motion
// with no bend but not with sweep_bend's.
TEST(RehearsalSkip, TheBendKeepsAnArcsBulgeInTheSweptBox) {
  const RobotModel& isac = test::isac();
  const ArmModel& a = isac.arm(Arm::right);
  KinematicsWorkspace ws;
  int tried = 0;
  for (int joint = 0; joint < 3; ++joint) {
    JointVector q0 = a.home;
    q0[joint] = std::clamp(q0[joint] - 0.3, a.lower[joint], a.upper[joint] - 0.6);
    JointVector q1 = q0;
    q1[joint] += 0.6;
    const JointVector middle = (q0 + q1) / 2;
    forward_kinematics(isac, Arm::right, q0, ws);
    const ArmCapsules c0 = link_capsules(a, ws);
    forward_kinematics(isac, Arm::right, q1, ws);
    const ArmCapsules c1 = link_capsules(a, ws);
    forward_kinematics(isac, Arm::right, middle, ws);
    const LinkCapsule hand = link_capsules(a, ws).back(), &h0 = c0.back(), &h1 = c1.back();
    // The axis along which the middle hand's tip sticks out of the ends' box the most.
    Bounds ends(h0);
    ends.extend(Bounds(h1));
    const Vec3 &lo = ends.lo, &hi = ends.hi;
    int axis = 0;
    double out = -1e9, sign = 1;
    for (int k = 0; k < 3; ++k)
      for (const double s : {1.0, -1.0}) {
        const double beyond =
            s > 0 ? hand.b[k] + hand.radius - hi[k] : lo[k] - hand.b[k] + hand.radius;
        if (beyond > out) out = beyond, axis = k, sign = s;
      }
    if (out < 0.3) continue;  // this swing's arc stays in its box
    ++tried;
    Vec3 size = Vec3::Constant(4), centre = hand.b;
    size[axis] = out / 2;
    centre[axis] = (sign > 0 ? hi[axis] : lo[axis]) + sign * (out / 4 + 1e-3);
    Scene scene;
    scene.table_z = -200;
    scene.obstacles.push_back({"post", centre - Vec3(0, 0, size.z() / 2), size, "red"});
    const Box target{"box", Vec3(300, 300, -100), Vec3(10, 10, 10), "yellow"};
    RehearsalOptions options;
    CollisionChecker checker(isac, Arm::right, scene, target, options);
    CollisionReport report;
    EXPECT_EQ(checker.check(middle, false, Vec3::UnitX(), report), Verdict::collision_obstacle)
        << "joint " << joint;
    EXPECT_EQ(checker.check(q0, false, Vec3::UnitX(), report), Verdict::ok);
    EXPECT_EQ(checker.check(q1, false, Vec3::UnitX(), report), Verdict::ok);
    EXPECT_TRUE(checker.swept_clear(c0, c1, LinkDistances{}, false, false)) << "joint " << joint;
    EXPECT_FALSE(checker.swept_clear(c0, c1, checker.sweep_bend(q1 - q0), false, false))
        << "joint " << joint;
  }
  EXPECT_GE(tried, 1);
}

}  // namespace
}  // namespace cogil

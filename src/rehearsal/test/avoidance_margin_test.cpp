// The potential field (eq 73, Appendix B) through the normal path: generate_motion with
// Task::avoid_obstacles, rehearsed. What the code claims of an approved motion is
// RehearsalOptions::obstacle_margin: "cm kept between every link and an obstacle". Measured here
// on its own, with the path densely interpolated between via points (joint space, as the executor
// moves) and every link as the rehearsal models it (capsules of link 2, link 3, the wrist and the
// end-effector), against every obstacle.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "memory/library.h"
#include "rehearsal/rehearsal.h"
#include "robot/test/robot_test_util.h"

namespace cogil {
namespace {

std::vector<Behavior> push_right() {
  std::vector<Behavior> seq;
  for (const std::string name : {"reaching", "pushing right"})
    for (const Behavior& b : table4_behaviors())
      if (b.name == name) seq.push_back(b);
  return seq;
}

// Distance from the segment a-b to the box (0 inside): convex along the segment, so a ternary
// search over it finds the least.
double segment_box_distance(const Box& box, const Vec3& a, const Vec3& b) {
  const Vec3 c = box.centre(), half = box.size / 2;
  const auto at = [&](double t) {
    return ((a + (b - a) * t - c).cwiseAbs() - half).cwiseMax(0.0).norm();
  };
  double lo = 0, hi = 1;
  for (int i = 0; i < 100; ++i) {
    const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
    if (at(m1) < at(m2))
      hi = m2;
    else
      lo = m1;
  }
  return std::min({at(lo), at(0), at(1)});
}

// The least clearance (surface to surface, cm) of the arm's links from the obstacles over the
// joint path, `substeps` configurations between consecutive via points.
double least_clearance(Arm arm, const std::vector<JointVector>& path,
                       const std::vector<Box>& obstacles, int substeps) {
  const ArmModel& a = test::isac().arm(arm);
  KinematicsWorkspace ws;
  double least = 1e9;
  for (std::size_t k = 0; k < path.size(); ++k)
    for (int s = k == 0 ? substeps : 1; s <= substeps; ++s) {
      const JointVector q =
          k == 0 ? path[0]
                 : JointVector(path[k - 1] + (path[k] - path[k - 1]) * (1.0 * s / substeps));
      forward_kinematics(test::isac(), arm, q, ws);
      const auto& p = ws.joint_positions;
      const struct {
        Vec3 a, b;
        double r;
      } links[] = {{p[1], p[2], a.upper_arm_radius},
                   {p[2], p[3], a.forearm_radius},
                   {p[3], p[5], a.forearm_radius},
                   {p[5], hand_capsule_end(p[5], ws.tool_position, a.hand_radius), a.hand_radius}};
      for (const auto& l : links)
        for (const Box& o : obstacles)
          least = std::min(least, segment_box_distance(o, l.a, l.b) - l.r);
    }
  return least;
}

struct Outcome {
  int scenes = 0, approved = 0, rescued = 0;  // rescued: the plain motion hits, the field's not
  int hit = 0;                                // the field's motion hits an obstacle
  double least = 1e9;                         // cm, over the approved avoiding motions
};

// Seeded scenes: a box for the right hand to push to the right, one or two posts near the hand's
// way from home to the push (not on the box, not on the push point).
Outcome sweep(double margin, unsigned seed, int scenes, bool hand_clearance = true) {
  std::mt19937 rng(seed);
  const auto uniform = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  RehearsalOptions options;
  options.obstacle_margin = margin;
  KinematicsWorkspace ws;
  forward_kinematics(test::isac(), Arm::right, test::isac().arm(Arm::right).home, ws);
  const Vec3 home = ws.tool_position;
  Outcome out;
  while (out.scenes < scenes) {
    Scene scene;
    const Box box{"box", Vec3(uniform(42, 62), uniform(-45, -25), scene.table_z), Vec3(18, 18, 12),
                  "yellow"};
    const Vec3 approach = box.centre() + Vec3(0, 15, 0);  // the reach's end, beside the +y face
    const int posts = rng() % 2 + 1;
    for (int i = 0; i < posts; ++i) {
      const Vec3 along = home + (approach - home) * uniform(0.25, 0.75);
      const double side = uniform(2, 8);
      const Vec3 at(along.x() + uniform(-3, 3), along.y() + uniform(-3, 3), scene.table_z);
      scene.obstacles.push_back(
          {"post " + std::to_string(i), at, Vec3(side, side, uniform(25, 45)), "blue"});
    }
    bool clear = true;  // neither on the box, nor on the hand's start or the reach's end
    for (const Box& o : scene.obstacles) {
      const Box grown{"", o.position - Vec3(0, 0, 1), o.size + Vec3(8, 8, 2), ""};
      clear = clear && !overlaps(grown, box) && segment_box_distance(o, home, home) > 8 &&
              segment_box_distance(o, approach, approach) > 8;
    }
    if (!clear) continue;
    ++out.scenes;
    Task task;
    task.target = box;
    task.direction = Direction::right;
    task.obstacles = scene.obstacles;
    task.avoid_obstacles = true;
    // As the executive generates it: the field keeps the hand's radius and the margin.
    if (hand_clearance) task.hand_clearance = test::isac().arm(Arm::right).hand_radius + margin;
    const auto motion = generate_motion(push_right(), task, home);
    const Rehearsal r = rehearse(test::isac(), Arm::right, motion, scene, box, options);
    out.hit += r.verdict == Verdict::collision_obstacle;
    if (!r.ok()) continue;
    ++out.approved;
    task.avoid_obstacles = false;
    out.rescued += !rehearse(test::isac(), Arm::right, generate_motion(push_right(), task, home),
                             scene, box, options)
                        .ok();
    out.least = std::min(out.least, least_clearance(Arm::right, r.joint_path, scene.obstacles, 40));
  }
  return out;
}

// The rehearsal's claim holds for the field's motions it approves: every link keeps the margin,
// to within what checks a swept_step apart can miss (a link of radius r passing an edge between
// two checks comes closer than either by at most R - sqrt(R^2 - step^2 / 4), R = r + margin:
// 0.02-0.03 cm here). The field does real work: in some scenes the plain motion hits a post
// and the field's does not.
TEST(AvoidanceMargin, ApprovedAvoidingMotionsKeepTheMarginAlongTheWholeArm) {
  const double step = RehearsalOptions{}.swept_step;
  const ArmModel& arm = test::isac().arm(Arm::right);
  const double thinnest = std::min({arm.upper_arm_radius, arm.forearm_radius, arm.hand_radius});
  for (const double margin : {0.0, 1.0, 2.0}) {
    const Outcome o = sweep(margin, 2013, 40);
    const double R = thinnest + margin, missed = R - std::sqrt(R * R - step * step / 4);
    EXPECT_GE(o.approved, 5) << "margin " << margin;
    EXPECT_GE(o.rescued, 3) << "margin " << margin;
    EXPECT_GT(o.least, margin - missed) << "margin " << margin;
    // Steering the tool point around obstacles grown by the hand's radius keeps the hand off
    // them more often than steering it around the bare obstacles.
    const Outcome bare = sweep(margin, 2013, 40, false);
    EXPECT_LT(o.hit, bare.hit) << "margin " << margin;
    EXPECT_GE(o.approved, bare.approved) << "margin " << margin;
    std::printf("margin %.1f cm, the field around the bare posts: %d approved, %d hit\n", margin,
                bare.approved, bare.hit);
    std::printf(
        "margin %.1f cm: %d of %d scenes approved (%d only with the field; the field's "
        "motion hits a post in %d), least clearance %.3f cm (allowed %.3f)\n",
        margin, o.approved, o.scenes, o.rescued, o.hit, o.least, margin - missed);
  }
}

}  // namespace
}  // namespace cogil

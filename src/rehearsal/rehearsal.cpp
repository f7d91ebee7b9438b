#include "rehearsal/rehearsal.h"

#include <cmath>

#include "rehearsal/arms.h"
#include "rehearsal/collision.h"

namespace cogil {

const char* to_string(Verdict verdict) {
  switch (verdict) {
    case Verdict::ok:
      return "ok";
    case Verdict::out_of_workspace:
      return "out_of_workspace";
    case Verdict::unreachable:
      return "unreachable";
    case Verdict::collision_object:
      return "collision_object";
    case Verdict::collision_obstacle:
      return "collision_obstacle";
    case Verdict::collision_arm:
      return "collision_arm";
  }
  return "?";
}

std::string describe(Verdict verdict) {
  switch (verdict) {
    case Verdict::ok:
      return "can carry out the task";
    case Verdict::out_of_workspace:
      return "the target is out of its working space";
    case Verdict::unreachable:
      return "cannot reach the box";
    case Verdict::collision_object:
      return "would collide with the object";
    case Verdict::collision_obstacle:
      return "would collide with the obstacle";
    case Verdict::collision_arm:
      return "would collide with the other arm";
  }
  return "?";
}

bool in_workspace(const WorkspaceParameters& w, const Vec3& p) {
  return p.squaredNorm() < w.length_shoulder * w.length_shoulder + w.length_arm * w.length_arm &&
         p.x() * p.x() + p.y() * p.y() > w.length_shoulder * w.length_shoulder;
}

bool in_arm_workspace(const WorkspaceParameters& w, const Vec3& shoulder, const Vec3& p) {
  return (p - shoulder).norm() < w.length_arm &&
         p.x() * p.x() + p.y() * p.y() > w.length_shoulder * w.length_shoulder;
}

namespace {

// Eq 74 for a hand that hangs straight down (the push orientation): the wrist, a hand length above
// the manipulation point, must lie within the upper arm + forearm of this arm's shoulder. As
// printed, about the base origin and with the whole arm, the test is the same for both arms.
struct ArmReach {
  Vec3 shoulder;
  double hand = 0, arm = 0;
};

// The arm's length is its links' up to the end-effector (for six joints P2-P3-P4-P6).
ArmReach arm_reach(const RobotModel& model, Arm arm) {
  KinematicsWorkspace ws;
  const ArmModel& a = model.arm(arm);
  forward_kinematics(model, arm, a.home, ws);
  const auto& p = ws.joint_positions;
  ArmReach reach{p[1], (ws.tool_position - p[a.dof - 1]).norm(), 0};
  for (const ArmLink& l : a.links)
    if (l.to < a.dof) reach.arm += (p[l.to] - p[l.from]).norm();
  return reach;
}

bool reachable_region(const ArmReach& r, const WorkspaceParameters& w, const Vec3& p) {
  const Vec3 wrist = p - kToolDown * r.hand;
  return (wrist - r.shoulder).norm() < r.arm &&
         p.x() * p.x() + p.y() * p.y() > w.length_shoulder * w.length_shoulder;  // eq 75
}

// Whether no link can fail a check at fraction t of the joint-space motion between two via points:
// each link's points move at most t * reach from the first and (1 - t) * reach from the second,
// and it has room for that from either (kSlack covers the rounding of the samples).
bool clear_sample(const LinkDistances& before, const LinkDistances& after,
                  const LinkDistances& reach, std::size_t links, double t) {
  constexpr double kSlack = 1e-9;
  for (std::size_t l = 0; l < links; ++l)
    if (!(before[l] - t * reach[l] > kSlack || after[l] - (1 - t) * reach[l] > kSlack))
      return false;
  return true;
}

// Which samples of the motion between two via points are left out (RehearsalOptions::
// skip_clear_samples): conservative advancement, the same outcome with fewer checks. Where the box
// that holds the links at both ends, grown by how far they can bend off their chords, clears
// everything, every sample, the via point's own too (CollisionChecker::swept_clear); else the
// samples that no link can reach a failing check from either end (clear_sample). A push moves the
// target at every sample, so its samples are all checked.
struct SampleSkip {
  bool any = false, all = false;
  LinkDistances room_before{}, room_after{}, reach{};

  bool skips(int s, int steps, std::size_t links) const {
    return any && (all || (s < steps && clear_sample(room_before, room_after, reach, links,
                                                     static_cast<double>(s) / steps)));
  }
};

SampleSkip sample_skip(const CollisionChecker& checker, const ArmCapsules& before,
                       const ArmCapsules& after, const JointVector& dq, int steps,
                       const BehaviorMotion& m, const RehearsalOptions& options) {
  SampleSkip skip;
  skip.any = options.skip_clear_samples && !m.pushes_target;
  if (!skip.any) return skip;
  const bool moves = steps > 1;  // else the via point alone is checked
  skip.all = checker.swept_clear(moves ? before : after, after,
                                 moves ? checker.sweep_bend(dq) : LinkDistances{}, m.touches_target,
                                 m.holds_target);
  if (!skip.all && moves) {
    skip.room_before = checker.clearance(before, m.touches_target, m.holds_target);
    skip.room_after = checker.clearance(after, m.touches_target, m.holds_target);
    skip.reach = checker.sweep_reach(dq);
  }
  return skip;
}

}  // namespace

Rehearsal rehearse(const RobotModel& model, Arm arm, const std::vector<BehaviorMotion>& motion,
                   const Scene& scene, const Box& target, const RehearsalOptions& options) {
  Rehearsal out;
  CollisionChecker checker(model, arm, scene, target, options);
  KinematicsWorkspace& ws = checker.workspace();
  const ArmModel& a = model.arm(arm);
  const WorkspaceParameters workspace = model.workspace(arm);
  const ArmReach reach = arm_reach(model, arm);
  const BehaviorMotion* push = nullptr;
  std::size_t via_points = 0;
  for (const BehaviorMotion& m : motion) {
    if (m.pushes_target && !push) push = &m;
    via_points += m.trajectory.size();
  }
  out.joint_path.reserve(via_points);
  JointVector q = a.home;
  ArmPoints previous{};        // of q, once a via point is passed
  ArmCapsules previous_links;  // the links there
  bool ws_at_q = false;        // the workspace holds q's forward kinematics
  IkOptions ik_options = options.ik;
  int k = 0, worst = -1;
  std::string worst_behavior;
  bool first = true;
  bool missed_before = false;
  int idle_via_point = -1;  // where the arm first met the idle arm (judged once all else passes)
  const std::string* idle_behavior = nullptr;
  auto failed = [&](Verdict v, int via_point, const std::string& behavior) {
    out.verdict = v;
    out.via_point = via_point;
    out.behavior = behavior;
    out.target_displacement = checker.displacement();
    return out;
  };
  for (const BehaviorMotion& m : motion) {
    for (std::size_t j = 0; j < m.trajectory.size(); ++j, ++k) {
      const Vec3& p = m.trajectory.points[j];
      // Eqs 74-75, about this arm's shoulder.
      if (!reachable_region(reach, workspace, p))
        return failed(Verdict::out_of_workspace, k, m.behavior);
      ik_options.seed_in_workspace = ws_at_q;
      ik_options.damping = first ? IkOptions{}.damping : options.ik.damping;
      // The first via point's seed is home. Within a run of misses the seed is the last miss's
      // closest pose, and the run's first miss had its attempt from home: a six-joint arm's
      // closest pose is isolated, and home finds it again (3B: within 2.5e-4 rad for 811 of 827
      // misses); a redundant arm's lies on a self-motion.
      ik_options.from_home = options.ik.from_home && !first && (!missed_before || a.redundant());
      const IkResult ik = inverse_kinematics(model, arm, ToolTarget{p, kToolDown, true}, q, ws,
                                             ik_options);  // eq 76
      missed_before = !ik.success;
      if (!ik.success && ik.position_error > out.largest_miss) {
        out.largest_miss = ik.position_error;
        worst = k;
        worst_behavior = m.behavior;
      }
      if (!push && out.largest_miss > options.reach_tolerance)
        return failed(Verdict::unreachable, k, m.behavior);
      // Eqs 77-80 at the via point and along the joint-space motion from the previous one. The
      // workspace holds the forward kinematics of ik.q (inverse_kinematics leaves it there).
      const JointVector from = first ? ik.q : q;
      const ArmPoints at_ik = arm_points(ws, a.dof);
      const int steps =
          first ? 1
                : std::max(1, static_cast<int>(std::ceil(largest_motion(previous, at_ik, a.dof) /
                                                         options.swept_step)));
      const ArmCapsules after = link_capsules(a, at_ik);
      const SampleSkip skip =
          sample_skip(checker, previous_links, after, ik.q - from, steps, m, options);
      previous = at_ik;
      previous_links = after;
      JointVector last_checked = ik.q;  // the workspace holds ik.q's forward kinematics
      bool ws_at_ik = true;  // no sample has moved the workspace off ik.q's forward kinematics
      for (int s = 1; s <= steps; ++s) {
        if (skip.skips(s, steps, a.links.size())) continue;
        const double t = static_cast<double>(s) / steps;
        const JointVector qs = from + (ik.q - from) * t;
        last_checked = qs;
        ++out.checks;
        CollisionReport report;
        const bool at_ik = ws_at_ik && qs == ik.q;
        ws_at_ik = at_ik;
        const Verdict v = at_ik ? checker.check_current(after, m.pushes_target, m.push_direction,
                                                        report, m.touches_target, m.holds_target)
                                : checker.check(qs, m.pushes_target, m.push_direction, report,
                                                m.touches_target, m.holds_target);
        if (v != Verdict::ok) {
          out.link = report.link;
          out.obstacle = report.box;
          return failed(v, k, m.behavior);
        }
        if (idle_via_point < 0 && checker.idle_arm_contact().link[0]) {
          idle_via_point = k;
          idle_behavior = &m.behavior;
        }
      }
      ws_at_q = last_checked == ik.q;
      q = ik.q;
      first = false;
      out.joint_path.push_back(q);
    }
  }
  if (push && checker.displacement().dot(push->push_direction) < options.push_success)
    return worst >= 0 ? failed(Verdict::unreachable, worst, worst_behavior)
                      : failed(Verdict::unreachable, k - 1, push->behavior);
  if (idle_via_point >= 0) {
    out.link = checker.idle_arm_contact().link;
    out.obstacle = checker.idle_arm_contact().box;
    return failed(Verdict::collision_arm, idle_via_point, *idle_behavior);
  }
  out.target_displacement = checker.displacement();
  return out;
}

}  // namespace cogil

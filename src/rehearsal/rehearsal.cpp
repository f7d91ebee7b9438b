#include "rehearsal/rehearsal.h"

#include <cmath>

#include "primitives/potential_field.h"

namespace cogil {

const char* to_string(Verdict verdict) {
  switch (verdict) {
    case Verdict::ok: return "ok";
    case Verdict::out_of_workspace: return "out_of_workspace";
    case Verdict::unreachable: return "unreachable";
    case Verdict::collision_object: return "collision_object";
    case Verdict::collision_obstacle: return "collision_obstacle";
  }
  return "?";
}

std::string describe(Verdict verdict) {
  switch (verdict) {
    case Verdict::ok: return "can carry out the task";
    case Verdict::out_of_workspace: return "the target is out of its working space";
    case Verdict::unreachable: return "cannot reach the box";
    case Verdict::collision_object: return "would collide with the object";
    case Verdict::collision_obstacle: return "would collide with the obstacle";
  }
  return "?";
}

namespace {

struct Segment {
  const char* link;
  Vec3 a, b;
  double radius;
  bool is_hand;
};

class Checker {
 public:
  Checker(const RobotModel& model, Arm arm, const Scene& scene, const Box& target,
          const RehearsalOptions& options)
      : model_(model), arm_(arm), scene_(scene), target_(target), options_(options) {
    for (const Box& o : scene.obstacles) obstacles_.push_back(box_obstacle(o));
  }

  // Collision verdict of configuration q, with the target pushed `displacement` along `d`.
  Verdict check(const JointVector& q, bool pushing, const Vec3& d, Rehearsal& out) {
    forward_kinematics(model_, arm_, q, ws_);
    const ArmModel& a = model_.arm(arm_);
    const auto& p = ws_.joint_positions;
    const Segment segments[] = {
        {"link 2", p[1], p[2], a.upper_arm_radius, false},
        {"link 3", p[2], p[3], a.forearm_radius, false},
        {"wrist", p[3], p[5], a.forearm_radius, false},
        {"end-effector", p[5], ws_.tool_position, a.hand_radius, true},
    };
    if (pushing) advance_target(d, a.hand_radius);
    BoxObstacle moved = box_obstacle(target_);
    moved.centre += displacement_;
    for (const Segment& s : segments) {
      for (std::size_t i = 0; i < obstacles_.size(); ++i)
        if (segment_hits(obstacles_[i], s.radius + options_.obstacle_margin, s.a, s.b))
          return fail(out, Verdict::collision_obstacle, s.link, scene_.obstacles[i].name);
      if (std::min(s.a.z(), s.b.z()) - s.radius < scene_.table_z && s.a.x() > 0)
        return fail(out, Verdict::collision_obstacle, s.link, "table");
      const double margin = s.is_hand && pushing ? s.radius - options_.contact_tolerance : s.radius;
      if (segment_hits(moved, margin, s.a, s.b))
        return fail(out, Verdict::collision_object, s.link, target_.name);
    }
    for (std::size_t i = 0; i < obstacles_.size(); ++i)
      if (!displacement_.isZero() && boxes_overlap(moved, obstacles_[i]))
        return fail(out, Verdict::collision_obstacle, "target", scene_.obstacles[i].name);
    return Verdict::ok;
  }

  const Vec3& displacement() const { return displacement_; }
  KinematicsWorkspace& workspace() { return ws_; }

 private:
  // The pushed face stays just ahead of the hand: the target moves as far as the hand presses.
  void advance_target(const Vec3& d, double hand_radius) {
    const BoxObstacle box = box_obstacle(target_);
    const double face = box.centre.dot(d) - box.size.cwiseProduct(d).cwiseAbs().sum() / 2;
    const double press = ws_.tool_position.dot(d) + hand_radius - face;
    const double moved = displacement_.dot(d);
    if (press > moved) displacement_ = d * press;
  }

  static bool boxes_overlap(const BoxObstacle& a, const BoxObstacle& b) {
    return ((a.centre - b.centre).cwiseAbs() - (a.size + b.size) / 2).maxCoeff() < 0;
  }

  Verdict fail(Rehearsal& out, Verdict v, const char* link, const std::string& what) {
    out.link = link;
    out.obstacle = what;
    return v;
  }

  const RobotModel& model_;
  Arm arm_;
  const Scene& scene_;
  const Box& target_;
  const RehearsalOptions& options_;
  std::vector<BoxObstacle> obstacles_;
  KinematicsWorkspace ws_;
  Vec3 displacement_ = Vec3::Zero();
};

// The farthest any joint or the tool point moves between two configurations.
double largest_motion(const RobotModel& model, Arm arm, const JointVector& q0,
                      const JointVector& q1, KinematicsWorkspace& ws) {
  forward_kinematics(model, arm, q0, ws);
  std::array<Vec3, kArmDof + 1> before;
  for (int i = 0; i < kArmDof; ++i) before[i] = ws.joint_positions[i];
  before[kArmDof] = ws.tool_position;
  forward_kinematics(model, arm, q1, ws);
  double most = (ws.tool_position - before[kArmDof]).norm();
  for (int i = 0; i < kArmDof; ++i) most = std::max(most, (ws.joint_positions[i] - before[i]).norm());
  return most;
}

}  // namespace

bool in_workspace(const WorkspaceParameters& w, const Vec3& p) {
  return p.squaredNorm() < w.length_shoulder * w.length_shoulder + w.length_arm * w.length_arm &&
         p.x() * p.x() + p.y() * p.y() > w.length_shoulder * w.length_shoulder;
}

// Eq 74 about the arm's own shoulder (as printed, about the base origin, it is the same for both
// arms and cannot tell them apart), eq 75 as printed (outside the torso's cylinder).
bool in_arm_workspace(const WorkspaceParameters& w, const Vec3& shoulder, const Vec3& p) {
  return (p - shoulder).norm() < w.length_arm &&
         p.x() * p.x() + p.y() * p.y() > w.length_shoulder * w.length_shoulder;
}

Rehearsal rehearse(const RobotModel& model, Arm arm, const std::vector<BehaviorMotion>& motion,
                   const Scene& scene, const Box& target, const RehearsalOptions& options) {
  Rehearsal out;
  Checker checker(model, arm, scene, target, options);
  KinematicsWorkspace& ws = checker.workspace();
  const ArmModel& a = model.arm(arm);
  const WorkspaceParameters workspace = model.workspace(arm);
  JointVector q = a.home;
  int k = 0;
  bool first = true;
  for (const BehaviorMotion& m : motion) {
    for (std::size_t j = 0; j < m.trajectory.size(); ++j, ++k) {
      const Vec3& p = m.trajectory.points[j];
      auto failed = [&](Verdict v) {
        out.verdict = v;
        out.via_point = k;
        out.behavior = m.behavior;
        out.target_displacement = checker.displacement();
        return out;
      };
      // Eqs 74-75, about this arm's shoulder.
      if (!in_arm_workspace(workspace, a.shoulder, p))
        return failed(Verdict::out_of_workspace);
      const IkResult ik = inverse_kinematics(model, arm, ToolTarget{p, kToolDown, true}, q, ws);  // eq 76
      if (!ik.success) return failed(Verdict::unreachable);
      // Eqs 77-80 at the via point and along the joint-space motion from the previous one.
      const JointVector from = first ? ik.q : q;
      const int steps = first ? 1
                              : std::max(1, static_cast<int>(std::ceil(
                                                largest_motion(model, arm, from, ik.q, ws) /
                                                options.swept_step)));
      for (int s = 1; s <= steps; ++s) {
        const JointVector qs = from + (ik.q - from) * (static_cast<double>(s) / steps);
        const Verdict v = checker.check(qs, m.pushes_target, m.push_direction, out);
        if (v != Verdict::ok) return failed(v);
      }
      q = ik.q;
      first = false;
      out.joint_path.push_back(q);
    }
  }
  out.target_displacement = checker.displacement();
  return out;
}

}  // namespace cogil

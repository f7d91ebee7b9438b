// rehearsal: the arms as capsules (eqs 78-80's link widths), and the two arms rehearsed against
// each other over time, as both run at once for a command with two goals (the end of Chapter III:
// "the two arms ... must not collide with each other").
#pragma once

#include <array>
#include <string>
#include <vector>

#include "rehearsal/rehearsal.h"

namespace cogil {

// One link of an arm as the rehearsal models it: the segment a-b grown by `radius`.
struct LinkCapsule {
  const char* link = "";  // the ArmLink's name: "link 2", "link 3", "wrist", "end-effector"
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();
  double radius = 0;
};

// An arm's capsules, the end-effector last; a fixed capacity, so no check allocates.
class ArmCapsules {
 public:
  void push_back(const LinkCapsule& c) { items_[size_++] = c; }
  std::size_t size() const { return size_; }
  const LinkCapsule& operator[](std::size_t i) const { return items_[i]; }
  const LinkCapsule& back() const { return items_[size_ - 1]; }
  const LinkCapsule* begin() const { return items_.data(); }
  const LinkCapsule* end() const { return items_.data() + size_; }

 private:
  std::array<LinkCapsule, kMaxArmLinks> items_{};
  std::size_t size_ = 0;
};

// The arm's links (ArmModel::links; for six joints link 2 (P2-P3, w2), link 3 (P3-P4, w3), the
// wrist (P4-P6) and the end-effector (P6 to the manipulation point, we)) at the configuration `ws`
// holds (after forward_kinematics). The end-effector's capsule ends at the manipulation point.
ArmCapsules link_capsules(const ArmModel& arm, const KinematicsWorkspace& ws);

// The gap between two capsules' surfaces (cm); negative when they overlap.
double capsule_gap(const LinkCapsule& x, const LinkCapsule& y);

// The joints' and the tool point's positions that `ws` holds (after forward_kinematics).
using ArmPoints = std::array<Vec3, kMaxArmDof + 1>;
ArmPoints arm_points(const KinematicsWorkspace& ws, int dof);
// The arm's links with its joints and tool point at `points`.
ArmCapsules link_capsules(const ArmModel& arm, const ArmPoints& points);

// The farthest any joint or the tool point moves between two configurations (cm).
double largest_motion(const ArmPoints& from, const ArmPoints& to, int dof);
double largest_motion(const RobotModel& model, Arm arm, const JointVector& q0,
                      const JointVector& q1, KinematicsWorkspace& ws);

// One arm's commanded joint path over time: q[k] at times[k] (s from the common start),
// interpolated linearly between, held before the first and after the last.
struct TimedJointPath {
  std::vector<double> times;
  std::vector<JointVector> q;
};

// The times of a motion's via points as the executor runs them: each behavior from where the
// previous one's hold ended, its own via point times kept, `settle_time` held after it.
std::vector<double> via_point_times(const std::vector<BehaviorMotion>& motion, double settle_time);

struct ArmsRehearsal {
  bool ok = true;
  double time = -1;  // s of the first contact, -1 when none
  std::string right_link, left_link;
  double clearance = 0;  // cm: the smallest gap between the arms over the whole motion
};

// Both arms' paths at once: at the via points' times and between them as often as any link
// moves `options.swept_step`; a gap below `options.arm_margin` is a contact.
ArmsRehearsal rehearse_arms(const RobotModel& model, const TimedJointPath& right,
                            const TimedJointPath& left, const RehearsalOptions& options = {});

}  // namespace cogil

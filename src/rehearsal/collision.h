// rehearsal: the Obstacle-Collision Detection Module (eqs 78-80) for one arm configuration, with
// the target moved as far as the pushing hand has pressed it. Allocates nothing per check.
#pragma once

#include <vector>

#include "primitives/potential_field.h"
#include "rehearsal/arms.h"
#include "rehearsal/rehearsal.h"

namespace cogil {

struct CollisionReport {
  const char* link = "";  // "link 2", "link 3", "wrist", "end-effector" or "target"
  const char* box = "";   // the name of what it hit (points into the scene or "table")
};

// An axis-aligned box that holds capsules.
struct Bounds {
  Bounds() = default;
  explicit Bounds(const LinkCapsule& c);
  void extend(const Bounds& other);
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
};

// One value per link of the moving arm, in ArmModel::links' order.
using LinkDistances = std::array<double, kMaxArmLinks>;

class CollisionChecker {
 public:
  CollisionChecker(const RobotModel& model, Arm arm, const Scene& scene, const Box& target,
                   const RehearsalOptions& options);

  // Link 2 (P2-P3, w2), link 3 (P3-P4, w3), the wrist (P4-P6) and the end-effector (P6 to the
  // manipulation point, we) against every obstacle, the table and the target; the hand may touch
  // the target only while `pushing` along `direction`, and then pushes it (from the middle of the
  // face; off it the hand glances and moves nothing), or when `hand_touches`
  // (it closes on the target to grasp it). A target `in_hand` moves with the hand: not checked.
  // With RehearsalOptions::check_idle_arm every link also keeps arm_margin from the other arm's
  // links at its home pose (collision_arm).
  Verdict check(const JointVector& q, bool pushing, const Vec3& direction, CollisionReport& report,
                bool hand_touches = false, bool in_hand = false);
  // The same at the configuration whose forward kinematics workspace() holds.
  Verdict check_current(bool pushing, const Vec3& direction, CollisionReport& report,
                        bool hand_touches = false, bool in_hand = false);
  // The same with the arm's links `links` and its tool point at `tool` (workspace() unused).
  Verdict check_at(const ArmCapsules& links, const Vec3& tool, bool pushing, const Vec3& direction,
                   CollisionReport& report, bool hand_touches = false, bool in_hand = false);

  // How far each of `links` can move before a check with these flags, not pushing, could fail
  // (cm): a lower bound from bounding boxes (Bounds) of the gap to every obstacle, the table, the
  // idle arm while no contact with it is known, and the target unless the link may touch it.
  LinkDistances clearance(const ArmCapsules& links, bool hand_touches, bool in_hand) const;
  // The farthest any point of each link goes while the joints move linearly by `dq` (cm): the sum
  // over the joints that move it of |dq_i| times the chain's length from joint i to the link's
  // ends. Infinite for a link the bound does not cover (a capsule from an inner joint to the tool).
  LinkDistances sweep_reach(const JointVector& dq) const;
  // How far any point of each link can leave the chord between its positions at the two ends of
  // the joints' linear motion by `dq` (cm): S^2 rho / 4, S the sum of |dq_i| and rho the chain's
  // length from the first joint to the link's far end (|x''| <= 2 S^2 rho, and a curve leaves its
  // chord by at most t (1 - t) / 2 max |x''|). Infinite where sweep_reach is.
  LinkDistances sweep_bend(const JointVector& dq) const;
  // True only where no configuration of a joint-space motion can fail a check with these flags,
  // not pushing: each link, `before` at its start and `after` at its end, stays within `bend`
  // (sweep_bend) of the box that holds it at both ends, and that box, so grown, clears all that
  // a check tests (room, idle_clear). A sufficient test: false says nothing. With before = after
  // and bend 0, for one configuration.
  bool swept_clear(const ArmCapsules& before, const ArmCapsules& after, const LinkDistances& bend,
                   bool hand_touches, bool in_hand) const;

  const Vec3& displacement() const { return displacement_; }
  // The first contact with the idle arm (RehearsalOptions::check_idle_arm), empty link when none.
  // It does not end a check: a motion that fails otherwise keeps that verdict.
  const CollisionReport& idle_arm_contact() const { return idle_hit_; }
  KinematicsWorkspace& workspace() { return ws_; }

 private:
  bool advance_target(const Vec3& tool, const Vec3& direction, double hand_radius);
  // Records in idle_hit_ the first of the idle arm's capsules that `s`, link `i` of this arm,
  // comes within arm_margin of.
  void note_idle_contact(std::size_t i, const LinkCapsule& s);
  // The least room of a link held in `bounds` to the table, the obstacles (less obstacle_margin)
  // and, with `target`, the moved target's box.
  double room(const Bounds& bounds, const Bounds* target) const;
  // swept_clear's test of link l against the idle arm: by note_idle_contact's last gap less how
  // far the link's ends have gone since and `bend`, else by bounding boxes.
  bool idle_clear(std::size_t l, const LinkCapsule& before, const LinkCapsule& after,
                  const Bounds& swept, double bend) const;
  // Sets displacement_ and the moved target's box and bounds.
  void move_target(const Vec3& displacement);

  const RobotModel& model_;
  Arm arm_;
  const Scene& scene_;
  const Box& target_;
  const RehearsalOptions& options_;
  std::vector<BoxObstacle> obstacles_;
  std::vector<Bounds> obstacle_bounds_;
  // reach_[l][i]: the chain's length from joint i to the farther end of link l that joint i moves.
  std::array<std::array<double, kMaxArmDof>, kMaxArmLinks> reach_{};
  std::array<double, kMaxArmLinks> bend_reach_{};  // the largest of reach_[l]
  bool check_idle_ = false;
  ArmCapsules idle_{};                              // the other arm at home
  std::array<Bounds, kMaxArmLinks> idle_bounds_{};  // each of its capsules'
  Bounds idle_all_;                                 // all of them
  Arm idle_arm_ = Arm::left;
  std::string idle_name_;  // the idle arm's link that was met, "the left arm's link 3"
  CollisionReport idle_hit_;
  // A lower bound of each link's gap to the idle arm, and the link's ends when it was taken. The
  // gap shrinks by no more than the ends move, so while the bound exceeds arm_margin by more than
  // that, the link cannot be within arm_margin and the check is left out (its outcome the same).
  struct IdleClearance {
    Vec3 a = Vec3::Zero(), b = Vec3::Zero();
    double gap = -1e300;
  };
  std::array<IdleClearance, kMaxArmLinks> idle_clearance_{};
  KinematicsWorkspace ws_;
  Vec3 displacement_ = Vec3::Zero();
  BoxObstacle moved_target_;  // the target moved by displacement_ (move_target)
  Bounds target_bounds_;      // its bounds
};

}  // namespace cogil

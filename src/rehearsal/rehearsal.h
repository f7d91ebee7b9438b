// rehearsal: the Internal Rehearsal System (eqs 74-80): kinematics, working-space test and
// collision of the arm's links with the target and the obstacles, for every via point and for the
// swept motion between them.
#pragma once

#include <string>
#include <vector>

#include "core/types.h"
#include "motion/task.h"
#include "robot/kinematics.h"

namespace cogil {

// The seed's codes 0 (ok), 1 (physical limitation) and 2 (collision), refined.
enum class Verdict {
  ok,
  out_of_workspace,
  unreachable,
  collision_object,
  collision_obstacle,
  collision_arm,  // the two arms, running at once, come closer than RehearsalOptions::arm_margin
};
const char* to_string(Verdict verdict);
std::string describe(Verdict verdict);  // "cannot reach the box" ...

struct RehearsalOptions {
  double swept_step = 1.0;         // cm: the most any link point moves between two checks
  double contact_tolerance = 0.5;  // cm: how deep the pushing hand may press into the target
  // cm kept between every link and an obstacle (Table 1's internal constraint 3, "keep the distance
  // between the hand and the obstacle larger than a predefined value"): tracking error and
  // sensing error eat into any smaller gap.
  double obstacle_margin = 0.0;
  // cm kept between the two arms when both move at once (rehearse_arms): each lags its commanded
  // path by up to a few cm in physics.
  double arm_margin = 3.0;
  // The other arm waits at its home pose: the moving arm's links are checked against its links as
  // well (the executive's one-arm attempts; not where the other arm moves too, as in a command
  // with two goals, whose arms rehearse_arms checks against each other).
  bool check_idle_arm = false;
  // Where eq 76 does not converge the executor commands the closest pose, so the rehearsal goes on
  // with that pose and judges the miss by what it does. A motion that pushes fails when the pushed
  // target is expected to move less than push_success along the push (CONTRACT.md's success of a
  // push); a motion without a push fails at a via point missed by more than reach_tolerance.
  double reach_tolerance = 1.0;  // cm
  double push_success = 5.0;     // cm
  // A push carries the target straight only from the middle of its face; nearer an edge it turns
  // the target more than it moves it (Mason's stable pushing). The rehearsal counts a press where
  // the tool point lies within this fraction of the face's half-width across the push.
  double push_face_fraction = 0.5;
  // Leave out the checks of a motion that provably passes: a via point's whole motion from the
  // previous one where the box of each link at both ends, grown by how far it can bend off its
  // chord, clears everything (CollisionChecker::swept_clear), else the swept samples between
  // them that no link can reach a failing check from either end. The same outcome as checking.
  bool skip_clear_samples = true;
  // Walk eq 76 along the path on the helper thread (core/beside.h) while this thread checks the
  // poses it has reached: the same rehearsal, in less time where two cores share a cache. Each
  // pose is one hand-off, so by default only where the helper's round trip says that pays
  // (close_beside_pays()); `always` wherever there is a helper (beside_pays()), `never` in turn.
  enum class Beside { never, where_close, always };
  Beside beside = Beside::where_close;
  // Eq 76 warm-starts from the previous via point; on a continuous path a failure from there is
  // nearly always real, so fewer restarts than a cold IK query needs, and the seed is near enough
  // for a lightly damped first step (the first via point, from home, takes IkOptions' default).
  // The rehearsal leaves out the attempt from home where it would repeat one: at the first via
  // point (its seed is home) and within a six-joint arm's run of misses (rehearsal.cpp); with
  // from_home false, everywhere.
  IkOptions ik = [] {
    IkOptions o;
    o.restarts = 0;
    o.position_tolerance = 0.02;
    o.damping = 1e-4;
    return o;
  }();
};

struct Rehearsal {
  Verdict verdict = Verdict::ok;
  int via_point = -1;    // first failing via point over the whole sequence, -1 when ok
  std::string behavior;  // the behavior it belongs to
  std::string link;      // "link 2", "link 3", "end-effector" for collisions
  std::string obstacle;  // the box it collides with
  std::vector<JointVector> joint_path;      // one configuration per via point (up to the failure)
  double largest_miss = 0;                  // cm: the worst via point the closest pose missed
  Vec3 target_displacement = Vec3::Zero();  // where the rehearsal expects the pushed target to go
  int checks = 0;                           // arm configurations checked for collisions
  bool beside = false;  // eq 76 was walked on the helper thread (RehearsalOptions::beside)

  bool ok() const { return verdict == Verdict::ok; }
};

// Rehearses the motion of one arm in `scene`; `target` is the box the task manipulates.
Rehearsal rehearse(const RobotModel& model, Arm arm, const std::vector<BehaviorMotion>& motion,
                   const Scene& scene, const Box& target, const RehearsalOptions& options = {});

// Eqs 74-75 as printed, for a point in the base frame.
bool in_workspace(const WorkspaceParameters& workspace, const Vec3& p);
// The test the rehearsal applies: eq 74 about this arm's shoulder, eq 75 as printed.
bool in_arm_workspace(const WorkspaceParameters& workspace, const Vec3& shoulder, const Vec3& p);

}  // namespace cogil

// execution: the executor. Drives the simulated body (execution/world.h) through a plan's via
// points with joint-level PID control (execution/controller.h) and reports what physics did: how
// far the target moved, what the arm touched, how close the hand came to the commanded point.
//
// Timing: each behavior's via points keep their times; after a behavior's last via point the
// controller holds it for `settle_time` (the seed's arm control waits at a goal) before the next
// behavior starts, and holds the end for `final_time` more.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "core/json_field.h"
#include "execution/controller.h"
#include "execution/world.h"
#include "executive/executive.h"

namespace cogil {

struct ExecutionOptions {
  WorldOptions world;
  // Each joint's closed loop (controller.h's pid_gains). At 3 Hz the hand lagged the 25 cm/s
  // reach by up to 3 cm and cut its corners, so arms the rehearsal approved touched obstacles
  // (Exp. 3B-5a-3, 6a-3, 7a-3); at 6 Hz none does.
  double control_bandwidth_hz = 6.0;
  // The loop's output is an acceleration that the arm's mass matrix turns into torques, with the
  // bias forces (gravity, Coriolis) added: computed-torque control, the closed loop the same at
  // every pose. false: the closed-loop PID of the seed's arm control module (Chapter IV) alone,
  // gains from the mass matrix's diagonal at the start, gravity held by the preloaded integral. The
  // plain PID is stable for ISAC, but on a Panda reaching far it rang at about 5 Hz (joints 1 and
  // 3, nearly parallel there, couple through the mass matrix's off-diagonal), and the hand met the
  // box it was to push.
  bool computed_torque = true;
  double settle_time = 0.5;  // s held at the end of each behavior
  double final_time = 0.5;   // s after the last behavior: the pushed target comes to rest
  // The body's systematic error (Experiment 1C): encoder reading minus true angle per joint, in
  // degrees. Zero is a perfectly calibrated arm.
  JointVector encoder_offset_right_deg = JointVector::Zero();
  JointVector encoder_offset_left_deg = JointVector::Zero();
  double success_distance = 5.0;  // cm the target must move along the commanded direction
  double reach_threshold = 12.0;  // cm: the seed's error threshold (success of a push-less motion)
  // cm from the tool point to the target within which a closing gripper takes hold of it
  double grip_reach = 1.5;
  double record_dt = 0.02;  // s between recorded samples; 0 records none
  // Told the simulated time and the run's end about every `progress_dt` of simulated time (the
  // dashboard's live status). Empty: not told.
  std::function<void(double t, double end)> on_progress;
  double progress_dt = 0.25;
  // Via points beyond the given joint path (a forced arm past its rehearsal's failure, or a path
  // never rehearsed): solved warm-started from the previous one as the rehearsal does (eq 76), so
  // the arm follows the path continuously instead of jumping to another IK branch mid-motion, and
  // where none converges the closest attempt is commanded.
  IkOptions ik = [] {
    IkOptions o;
    o.restarts = 0;
    return o;
  }();

  JointVector& encoder_offset_deg(Arm arm) {
    return arm == Arm::right ? encoder_offset_right_deg : encoder_offset_left_deg;
  }
  const JointVector& encoder_offset_deg(Arm arm) const {
    return arm == Arm::right ? encoder_offset_right_deg : encoder_offset_left_deg;
  }
};

// One recorded instant of the arm running the current behavior.
struct ExecutionSample {
  double t = 0;  // s
  Arm arm = Arm::right;
  JointVector q = JointVector::Zero();  // true joint angles, degrees
  Vec3 hand = Vec3::Zero();             // actual tool point, cm
  Vec3 commanded = Vec3::Zero();        // the via points' hand path at t, cm
  Vec3 target = Vec3::Zero();           // target footprint centre, cm
  int joints = 6;                       // the arm's dof: how many of q are its joints
};

// Where one behavior left the hand: its last via point against the tool point at the end of its
// hold (eq 29 for every behavior, as Table 15's "overall" error reads them from the encoders).
struct BehaviorEnd {
  std::string behavior;
  Arm arm = Arm::right;
  double start = 0, end = 0;      // s: its first via point, the end of its hold
  Vec3 commanded = Vec3::Zero();  // cm
  Vec3 actual = Vec3::Zero();     // cm, the true tool point
  Vec3 encoder = Vec3::Zero();    // cm, where the encoders' reading puts it (forward kinematics)
};

struct ExecutionResult {
  Strategy arm = Strategy::right;
  std::string target;  // the box it reports on
  // The CONTRACT's success. A push: target moved >= success_distance along the push direction, no
  // obstacle contact, no early target contact. No push: no contact of either kind,
  // reach_error <= reach_threshold and, when a behavior holds the target, the hand took hold of it.
  bool success = false;
  bool grasped = false;    // the gripper closed on the target (within grip_reach) and held it
  double grasp_time = -1;  // s, -1 when never
  Vec3 target_displacement = Vec3::Zero();  // cm
  double displacement_along = 0;            // cm along the commanded push direction
  bool obstacle_contact = false;            // any robot geom touched an obstacle
  // The arm touched the target before the push began, other than the hand closing on it or
  // holding it (behaviors that grasp, BehaviorMotion::touches_target).
  bool early_target_contact = false;
  std::string early_contact_link;        // the first early target contact: "right link 5" ...
  std::string early_contact_behavior;    // ... in this behavior ...
  double early_contact_time = -1;        // ... at this time (s), -1 when none
  bool table_contact = false;            // reported, not part of success
  bool arm_contact = false;              // the two arms touched each other (a failure)
  double arm_contact_time = -1;          // s, -1 when none
  bool target_obstacle_contact = false;  // the pushed target ran into an obstacle
  std::string contact_link;              // first obstacle contact: "right link 3" ...
  std::string contact_with;              // ... and the obstacle's name
  double contact_time = -1;              // s, -1 when none
  // Eq 29's quantities at the end of the reaching behavior (after its settle time).
  std::string reach_behavior;
  Vec3 reach_commanded = Vec3::Zero();  // cm: the behavior's last via point
  Vec3 reach_actual = Vec3::Zero();     // cm: the simulated tool point
  double reach_error = 0;               // cm: |commanded - actual|
  std::vector<BehaviorEnd> ends;        // one per behavior, in order
  double sim_time = 0;                  // s simulated
  double wall_time = 0;                 // s of computation
  std::vector<ExecutionSample> samples;
  // Both arms at once (a command with two goals): each goal's own outcome, in the command's order
  // (without samples). The result itself then reports the first goal's target and reach, every
  // contact of either, and success only when both goals succeed.
  std::vector<ExecutionResult> goals;
};

// One goal's share of a run with both arms at once.
struct GoalRun {
  Box target;  // the first goal's is the world's target; the second's must be a scene object
  Arm arm = Arm::right;
  std::vector<BehaviorMotion> motion;
  std::vector<JointVector> joint_path;
};

// The CONTRACT's "execution" object (arm, success, target_displacement, obstacle_contact,
// early_target_contact, reach_error) plus the details above; "trajectory" when asked for.
Json to_json(const ExecutionResult& result, bool with_trajectory = true);

// Runs `motion` with one arm. `joint_path` gives the commanded joint angles (rad) of the first
// via points, one per via point over the whole motion (a Rehearsal's joint_path); via points
// beyond it are solved by IK (tool axis down, warm-started). InputError for a bad scene (see
// validate_scene), an empty motion, a non-finite via point or joint angle, or a joint path longer
// than the motion.
ExecutionResult execute(const RobotModel& robot, const Scene& scene, const Box& target, Arm arm,
                        const std::vector<BehaviorMotion>& motion,
                        const std::vector<JointVector>& joint_path,
                        const ExecutionOptions& options = {});

// The same with an arm per behavior (a "both" plan); `joint_path` is used only when every
// behavior runs on the same arm (a both-arm Plan's joint_path belongs to its last single-arm
// attempt), otherwise every via point is solved by IK.
ExecutionResult execute(const RobotModel& robot, const Scene& scene, const Box& target,
                        const std::vector<BehaviorMotion>& motion, const std::vector<Arm>& arms,
                        const std::vector<JointVector>& joint_path,
                        const ExecutionOptions& options = {});

// Both goals at once, each on its own arm from the same start: one body, one clock. InputError
// unless there are two goals on two arms and the second goal's target is another scene object.
ExecutionResult execute_together(const RobotModel& robot, const Scene& scene,
                                 const std::vector<GoalRun>& goals,
                                 const ExecutionOptions& options = {});

// The joint-space reference the executor would follow for a plan's chosen motion: each arm's
// timed knots (rad) from the start at home, the arm without a behavior holding still; a two-goal
// plan's goals each on its arm; and each arm's gripper closure on the same clock (empty for an arm
// without a behavior). What the ROS trajectories carry (src/ros). InputError as execute_plan.
struct PlanSchedule {
  std::array<JointReference, 2> joints;
  std::array<GripperReference, 2> grippers;
};
PlanSchedule plan_schedule(const RobotModel& robot, const Plan& plan,
                           const ExecutionOptions& options = {});

// A plan's chosen motion (plan.motion, plan.motion_arms, plan.joint_path; a two-goal plan's
// goals together). InputError when the plan has no motion (decision learn) or the rehearsal
// approved none (decision refuse: the execution guard).
ExecutionResult execute_plan(const RobotModel& robot, const Scene& scene, const Box& target,
                             const Plan& plan, const ExecutionOptions& options = {});

}  // namespace cogil

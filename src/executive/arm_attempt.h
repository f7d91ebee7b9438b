// executive: one arm tried on one part of a task: its motion generated (with the compensator's
// stored error, eq 30), rehearsed, and where it hits an obstacle tried again avoiding it.
#pragma once

#include <string>
#include <vector>

#include "executive/executive.h"

namespace cogil {

class ArmPlanner {
 public:
  // InputError when the global planner's options are bad (it may be needed for any command).
  ArmPlanner(const RobotModel& robot, const Compensation& right, const Compensation& left,
             const PlanOptions& options)
      : robot_(robot), right_(right), left_(left), options_(options) {
    if (options.global_planning) options.global.validate();
  }

  // Why `arm` is left out: its stored error (eq 29) exceeds the compensator's threshold, too far
  // off for eq 30 to correct until it is calibrated again. Empty when it may be tried.
  std::string over_threshold(Arm arm) const;

  // The arm's motion for `part` of `task` in `scene` and its rehearsal. `avoid` generates the
  // reaches with the potential field (what "while avoiding obstacles" asks for).
  Attempt try_arm(Arm arm, const BehaviorSequence& part, const Task& task, const Scene& scene,
                  bool avoid) const;

  // try_arm, and whenever its motion hits an obstacle ISAC avoids it before giving the arm up
  // (the dissertation's text: trajectories that avoid a detected obstacle): the potential field,
  // then the global planner's way for the reach, each rehearsed again. A failed attempt keeps the
  // first motion's verdict.
  Attempt attempt(Arm arm, const BehaviorSequence& part, const Task& task,
                  const Scene& scene) const;

  // The joint path the body will follow for an attempt, on the executor's clock: the rehearsal's
  // where it covers the motion, else (an arm with a stored error, whose compensated via points the
  // executor solves) eq 76 along the via points, warm-started as the rehearsal does.
  TimedJointPath body_path(Arm arm, const Attempt& a) const;

 private:
  const Compensation& compensation(Arm arm) const { return arm == Arm::right ? right_ : left_; }
  std::vector<BehaviorMotion> generate_for(Arm arm, const BehaviorSequence& part, const Task& task,
                                           bool compensate, bool avoid) const;

  const RobotModel& robot_;
  const Compensation& right_;
  const Compensation& left_;
  const PlanOptions& options_;
};

}  // namespace cogil

// execution: calibrating the compensator on the body (eq 29), the measurement Experiment 1C makes
// once per case made at a set of probe points per arm.
//
// A probe is Table 4's reaching toward the push point of an 18 x 18 x 12 cm probe block on the
// table, pushed outward (the right arm to the right, the left to the left): the reach every
// push task makes, coming down from above the block. Five blocks per arm, spread over the table
// in front of its shoulder (y = -+25 cm): x 45 and 65 cm at two distances beside the shoulder and
// one toward the middle, none at Experiment 1C's locations.
//
// What is measured: the true tool point, as a camera watching the hand (Experiment 1C: the
// distance from the end-effector to the push point) or the probe's contact would see it. The
// encoders cannot see a miscalibration: the PID drives their reading to the command, so forward
// kinematics of the reading puts the hand where it was sent (`encoder_error` shows it).
#pragma once

#include <string>
#include <vector>

#include "execution/compensator.h"
#include "memory/library.h"

namespace cogil {

// Experiment 1C's reach: Table 4's reaching toward the push point of `box` for a push along
// `direction`, its goal shifted by `compensation` (eq 30), run on the body with `options`.
ExecutionResult execute_reach(const RobotModel& robot, Arm arm, const Box& box, Direction direction,
                              const Vec3& compensation, const ExecutionOptions& options);

struct Probe {
  Box block;
  Vec3 desired = Vec3::Zero();        // cm: the reach's goal
  Vec3 actual = Vec3::Zero();         // cm: the tool point the body reached
  Vec3 error = Vec3::Zero();          // eq 29: desired - actual
  Vec3 encoder_error = Vec3::Zero();  // desired - forward kinematics of the encoders' reading
};

struct Calibration {
  Arm arm = Arm::right;
  std::vector<Probe> probes;
  Vec3 error = Vec3::Zero();  // the mean of the probes' errors: what the compensator stores
  double spread = 0;          // cm: RMS distance of the probes' errors from the mean
  double magnitude() const { return error.norm(); }
};

// The probe blocks of `arm` (see above).
std::vector<Box> calibration_probes(Arm arm);

// Moves `arm` to each probe on the body `options` describes and measures eq 29 there.
Calibration calibrate(const RobotModel& robot, Arm arm, const ExecutionOptions& options = {});

// "none" (a calibrated body) or "isac" (with_isac_body_error); InputError naming --body-error.
ExecutionOptions body_error_options(const std::string& name);

struct StoredCalibration {
  bool stored = false;
  double threshold = 12.0;  // cm, the library's
  std::string reason;       // why not, when not stored
};

// Stores the calibration's error for its arm, keeping the stored threshold, unless its magnitude
// exceeds that threshold: the arm is then too far off for the compensator, and nothing changes.
StoredCalibration store_calibration(BehaviorLibrary& library, const Calibration& calibration);
// The same for several arms, written in one transaction (all that may be stored, or none when
// the write fails).
std::vector<StoredCalibration> store_calibrations(BehaviorLibrary& library,
                                                  const std::vector<Calibration>& calibrations);

Json to_json(const Calibration& calibration, const StoredCalibration& stored);

}  // namespace cogil

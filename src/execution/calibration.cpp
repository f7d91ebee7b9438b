#include "execution/calibration.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/error.h"
#include "core/files.h"
#include "motion/task.h"

namespace cogil {

ExecutionResult execute_reach(const RobotModel& robot, Arm arm, const Box& box, Direction direction,
                              const Vec3& compensation, const ExecutionOptions& options) {
  // Table 4's reaching {0, 0, 1} and pushing {1, 0, 1}, by their features.
  static const Behavior reaching = manual_behavior("reach", table1(0, 0, 1));
  static const Behavior pushing = manual_behavior("push", table1(1, 0, 1));
  Scene scene;
  scene.objects.push_back(box);
  Task task;
  task.target = box;
  task.direction = direction;
  task.compensation = compensation;
  KinematicsWorkspace ws;
  forward_kinematics(robot, arm, robot.arm(arm).home, ws);
  const BehaviorMotion reach = generate_motion({reaching, pushing}, task, ws.tool_position).front();
  return execute(robot, scene, box, arm, {reach}, {}, options);
}

std::vector<Box> calibration_probes(Arm arm) {
  const double side = arm == Arm::right ? -1 : 1;
  std::vector<Box> probes;
  for (const auto& [x, y] : {std::pair{45.0, 50.0}, std::pair{65.0, 50.0}, std::pair{45.0, 32.0},
                             std::pair{65.0, 32.0}, std::pair{50.0, 10.0}})
    probes.push_back({"probe", Vec3(x, side * y, -46), Vec3(18, 18, 12), "gray"});
  return probes;
}

Calibration calibrate(const RobotModel& robot, Arm arm, const ExecutionOptions& options) {
  Calibration c;
  c.arm = arm;
  const Direction outward = arm == Arm::right ? Direction::right : Direction::left;
  for (const Box& block : calibration_probes(arm)) {
    const ExecutionResult r = execute_reach(robot, arm, block, outward, Vec3::Zero(), options);
    Probe p{block, r.reach_commanded, r.reach_actual, compensation_error(r), Vec3::Zero()};
    p.encoder_error = compensation_error(r.reach_commanded, r.ends.front().encoder);
    c.error += p.error / static_cast<double>(calibration_probes(arm).size());
    c.probes.push_back(p);
  }
  for (const Probe& p : c.probes) c.spread += (p.error - c.error).squaredNorm() / c.probes.size();
  c.spread = std::sqrt(c.spread);
  return c;
}

ExecutionOptions body_error_options(const std::string& name) {
  if (name == "none") return {};
  if (name == "isac") return with_isac_body_error();
  throw_input_error("command line", "--body-error", "'" + name + "'", "is not one of: none, isac");
}

std::vector<StoredCalibration> store_calibrations(BehaviorLibrary& library,
                                                  const std::vector<Calibration>& calibrations) {
  std::vector<StoredCalibration> out;
  std::vector<std::pair<Arm, Compensation>> writes;
  for (const Calibration& c : calibrations) {
    Compensation stored = library.compensation(c.arm);
    StoredCalibration s{false, stored.threshold, ""};
    if (c.magnitude() > stored.threshold) {
      char why[160];
      std::snprintf(why, sizeof why,
                    "the %s arm's error %.2f cm exceeds the threshold %.2f cm: the compensator "
                    "cannot correct it",
                    to_string(c.arm), c.magnitude(), stored.threshold);
      s.reason = why;
    } else {
      stored.error = c.error;
      writes.emplace_back(c.arm, stored);
      s.stored = true;
    }
    out.push_back(s);
  }
  if (!writes.empty()) library.set_compensations(writes);
  return out;
}

StoredCalibration store_calibration(BehaviorLibrary& library, const Calibration& c) {
  return store_calibrations(library, {c}).front();
}

Json to_json(const Calibration& c, const StoredCalibration& s) {
  Json probes = Json::array();
  for (const Probe& p : c.probes)
    probes.push_back({{"block", to_json(p.block.position)},
                      {"desired", to_json(p.desired)},
                      {"actual", to_json(p.actual)},
                      {"error", to_json(p.error)},
                      {"magnitude", p.error.norm()},
                      {"encoder_error", to_json(p.encoder_error)}});
  Json j = {{"arm", to_string(c.arm)}, {"error", to_json(c.error)}, {"magnitude", c.magnitude()},
            {"spread", c.spread},      {"probes", probes},          {"stored", s.stored},
            {"threshold", s.threshold}};
  if (!s.stored) j["reason"] = s.reason;
  return j;
}

}  // namespace cogil

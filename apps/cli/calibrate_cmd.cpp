#include <cstdio>

#include "apps/cli/common.h"
#include "core/files.h"
#include "execution/calibration.h"

namespace cogil::cli {

void add_calibrate_command(CLI::App& app) {
  struct Options {
    std::string library, arm, body_error = "none", robot;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate", "Measure each arm's error on the body at probe points (eq 29) and store it");
  cmd->add_option("--library", options->library, "The library file (SQLite)")->required();
  cmd->add_option("--arm", options->arm, "Only this arm (default: both)")
      ->check(CLI::IsMember({"right", "left"}));
  cmd->add_option("--body-error", options->body_error,
                  "The simulated body's miscalibration: none, or isac (Experiment 1C's offsets)")
      ->check(CLI::IsMember({"none", "isac"}));
  cmd->add_option("--robot", options->robot, "The robot: a URDF or a robot description (.json)");
  cmd->add_flag("--json", options->json, "Print one JSON document");
  cmd->callback([options] {
    BehaviorLibrary library(options->library);
    const ExecutionOptions body = body_error_options(options->body_error);
    const RobotModel robot =
        read_robot_model(options->robot.empty() ? default_robot_urdf() : options->robot);
    std::vector<Calibration> measured;  // every arm measured before anything is written
    for (Arm arm : kArms)
      if (options->arm.empty() || options->arm == to_string(arm))
        measured.push_back(calibrate(robot, arm, body));
    Json report = {{"library", options->library}, {"arms", Json::array()}};
    const std::vector<StoredCalibration> stored = store_calibrations(library, measured);
    for (std::size_t i = 0; i < measured.size(); ++i) {
      const Calibration& c = measured[i];
      const StoredCalibration& s = stored[i];
      report["arms"].push_back(to_json(c, s));
      if (options->json) continue;
      std::printf(
          "%s arm: error (%.2f, %.2f, %.2f) cm, %.2f cm, spread %.2f cm over %zu probes: %s\n",
          to_string(c.arm), c.error.x(), c.error.y(), c.error.z(), c.magnitude(), c.spread,
          c.probes.size(), s.stored ? "stored" : ("not stored: " + s.reason).c_str());
    }
    if (options->json) print_json(report);
  });
}

}  // namespace cogil::cli

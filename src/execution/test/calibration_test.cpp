#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <map>

#include "core/error.h"
#include "execution/calibration.h"
#include "fixtures.h"

namespace cogil {
namespace {

using test::robot;

const Calibration& isac_calibration(Arm arm) {
  static std::map<Arm, Calibration> done;
  if (!done.count(arm)) done[arm] = calibrate(robot(), arm, with_isac_body_error());
  return done[arm];
}

// Experiment 1C's box locations, none of them a probe.
std::vector<Box> unprobed_boxes(Arm arm) {
  std::vector<Box> boxes;
  for (const Vec3& p :
       {Vec3(40, -40, -46), Vec3(55, -40, -46), Vec3(70, -40, -46), Vec3(55, -25, -46)})
    boxes.push_back({"box", Vec3(p.x(), arm == Arm::right ? p.y() : -p.y(), p.z()),
                     Vec3(18, 18, 12), "yellow"});
  return boxes;
}

TEST(Calibration, ReducesTheErrorOfAMiscalibratedBodyAwayFromTheProbes) {
  for (Arm arm : kArms) {
    const Calibration& c = isac_calibration(arm);
    ASSERT_EQ(c.probes.size(), calibration_probes(arm).size());
    EXPECT_GT(c.magnitude(), 1.0) << to_string(arm);
    const Direction outward = arm == Arm::right ? Direction::right : Direction::left;
    double before = 0, after = 0;
    for (const Box& box : unprobed_boxes(arm)) {
      for (const Box& probe : calibration_probes(arm)) ASSERT_NE(probe.position, box.position);
      const ExecutionOptions body = with_isac_body_error();
      const ExecutionResult off = execute_reach(robot(), arm, box, outward, Vec3::Zero(), body);
      const ExecutionResult on = execute_reach(robot(), arm, box, outward, c.error, body);
      before += off.reach_error / 4;
      after += (off.reach_commanded - on.reach_actual).norm() / 4;  // from the uncompensated goal
    }
    EXPECT_LT(after, 0.5 * before) << to_string(arm) << ": before " << before << " after " << after;
  }
}

TEST(Calibration, TheEncodersCannotSeeTheMiscalibration) {
  for (const Probe& p : isac_calibration(Arm::right).probes) {
    EXPECT_GT(p.error.norm(), 1.0);
    EXPECT_LT(p.encoder_error.norm(), 0.5);
  }
}

TEST(Calibration, ACalibratedBodyMeasuresAlmostNothing) {
  for (Arm arm : kArms) {
    const Calibration c = calibrate(robot(), arm);
    EXPECT_LT(c.magnitude(), 0.5) << to_string(arm);
    for (const Probe& p : c.probes) EXPECT_LT(p.error.norm(), 0.5) << to_string(arm);
  }
}

TEST(Calibration, AnErrorAboveTheThresholdIsNotStored) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("cogil_calibration_" + std::to_string(::getpid()) + ".db");
  std::filesystem::remove(path);
  {
    BehaviorLibrary library(path.string());
    const Calibration& c = isac_calibration(Arm::right);
    library.set_compensation(Arm::right, {Vec3(0.5, 0, 0), 1.0});
    const StoredCalibration refused = store_calibration(library, c);
    EXPECT_FALSE(refused.stored);
    EXPECT_NE(refused.reason.find("threshold"), std::string::npos) << refused.reason;
    EXPECT_EQ(library.compensation(Arm::right).error, Vec3(0.5, 0, 0));
    EXPECT_EQ(to_json(c, refused)["stored"], false);

    library.set_compensation(Arm::right, {Vec3::Zero(), 12.0});
    const StoredCalibration kept = store_calibration(library, c);
    EXPECT_TRUE(kept.stored);
    EXPECT_EQ(library.compensation(Arm::right).error, c.error);
    EXPECT_EQ(library.compensation(Arm::right).threshold, 12.0);
  }
  std::filesystem::remove(path);
}

TEST(Calibration, UnknownBodyErrorIsBadInput) {
  EXPECT_THROW(body_error_options("wobbly"), InputError);
  EXPECT_EQ(body_error_options("isac").encoder_offset_deg(Arm::left),
            isac_encoder_offset_deg(Arm::left));
}

}  // namespace
}  // namespace cogil

// Robot descriptions (JSON beside a URDF): ISAC through its description is ISAC; the dual UR5e
// (data/robot/dual_ur5e.json) loads, has a hand-down home above the table and solves IK.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "core/error.h"
#include "core/files.h"
#include "robot/kinematics.h"
#include "robot_test_util.h"

namespace cogil {
namespace {

const RobotModel& ur5e() {
  static const RobotModel model = read_robot_model(data_path("robot/dual_ur5e.json"));
  return model;
}

void expect_same_arm(const ArmModel& a, const ArmModel& b) {
  EXPECT_EQ(a.arm, b.arm);
  EXPECT_EQ(a.tool_link, b.tool_link);
  EXPECT_EQ(a.dof, b.dof);
  for (int i = 0; i < a.dof; ++i) {
    const JointModel &x = a.joints[i], &y = b.joints[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_TRUE(x.origin.matrix() == y.origin.matrix()) << x.name;
    EXPECT_TRUE(x.axis == y.axis) << x.name;
    EXPECT_EQ(x.lower, y.lower) << x.name;
    EXPECT_EQ(x.upper, y.upper) << x.name;
    EXPECT_EQ(x.velocity, y.velocity) << x.name;
    EXPECT_EQ(x.effort, y.effort) << x.name;
  }
  EXPECT_TRUE(a.tool.matrix() == b.tool.matrix());
  EXPECT_EQ(a.upper_arm_radius, b.upper_arm_radius);
  EXPECT_EQ(a.forearm_radius, b.forearm_radius);
  EXPECT_EQ(a.hand_radius, b.hand_radius);
  EXPECT_TRUE(a.shoulder == b.shoulder);
  EXPECT_TRUE(a.lower == b.lower);
  EXPECT_TRUE(a.upper == b.upper);
  EXPECT_TRUE(a.home == b.home) << a.home.transpose() << " vs " << b.home.transpose();
}

TEST(RobotDescription, IsacThroughItsDescriptionIsIsac) {
  const RobotModel described = read_robot_model(data_path("robot/isac.json"));
  EXPECT_EQ(described.name(), test::isac().name());
  EXPECT_EQ(described.source(), data_path("robot/isac.json"));
  EXPECT_EQ(std::filesystem::path(described.urdf()).lexically_normal(),
            std::filesystem::path(test::isac().urdf()).lexically_normal());
  for (Arm arm : kArms) expect_same_arm(described.arm(arm), test::isac().arm(arm));
}

// A description file in the test's temporary folder pointing at ISAC's URDF.
std::string write_description(const std::string& name, const std::string& arms_and_more) {
  const std::string path = ::testing::TempDir() + "/" + name + ".json";
  std::ofstream(path) << R"({"urdf": ")" << default_robot_urdf() << R"(", )" << arms_and_more
                      << "}";
  return path;
}

std::string error_of(const std::string& path) {
  try {
    read_robot_model(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

constexpr const char* kArmsOk =
    R"("arms": {"right": {"tool": "right_tool"}, "left": {"tool": "left_tool"}})";

TEST(RobotDescription, RadiiFromTheUrdfWinUnlessOverridden) {
  const std::string kept = write_description(
      "kept", R"("arms": {"right": {"tool": "right_tool", "radii_cm": {"upper_arm": 9}},
                          "left": {"tool": "left_tool"}})");
  EXPECT_EQ(read_robot_model(kept).arm(Arm::right).upper_arm_radius, 6.0);  // the URDF's
  const std::string over = write_description(
      "over", R"("arms": {"right": {"tool": "right_tool", "radii_cm": {"upper_arm": 9},
                          "radii_override_urdf": true}, "left": {"tool": "left_tool"}})");
  const RobotModel m = read_robot_model(over);
  EXPECT_EQ(m.arm(Arm::right).upper_arm_radius, 9.0);
  EXPECT_EQ(m.arm(Arm::right).forearm_radius, 5.0);  // not given: the URDF's
  EXPECT_EQ(m.arm(Arm::left).upper_arm_radius, 6.0);
}

TEST(RobotDescription, HomeLimitsAndTorquesFromTheDescription) {
  const std::string path = write_description(
      "home_ok", R"("arms": {"right": {"tool": "right_tool", "home_rad": [0.3, 0.2, 1, 0, 0, 0],
                   "upper_rad": [2.5, 1.9, 2.6, 2, 1.75, 2.9], "effort_nm": [9, 9, 9, 9, 9, 9]},
                   "left": {"tool": "left_tool"}})");
  const RobotModel m = read_robot_model(path);
  const ArmModel& right = m.arm(Arm::right);
  JointVector home = JointVector::Zero();
  home.head<6>() << 0.3, 0.2, 1, 0, 0, 0;
  EXPECT_TRUE(right.home == home);
  EXPECT_EQ(right.upper[0], 2.5);
  EXPECT_EQ(right.joints[0].upper, 2.5);
  EXPECT_EQ(right.lower[0], -0.75);  // not given: the URDF's
  EXPECT_EQ(right.joints[3].effort, 9);
  EXPECT_TRUE(m.arm(Arm::left).home == test::isac().arm(Arm::left).home);  // derived
}

TEST(RobotDescription, BadInputNamesFileFieldAndValue) {
  const std::string missing =
      write_description("missing", R"("arms": {"right": {"tool": "right_tool"}})");
  EXPECT_EQ(error_of(missing), missing + ": arms.left: is missing");
  const std::string radius = write_description(
      "radius", R"("arms": {"right": {"tool": "right_tool", "radii_cm": {"hand": -4}},
                            "left": {"tool": "left_tool"}})");
  EXPECT_EQ(error_of(radius), radius + ": arms.right.radii_cm.hand: -4 is not positive");
  const std::string unknown =
      write_description("unknown", R"("arms": {"right": {"tool": "right_tool", "tool_link": "x"},
                             "left": {"tool": "left_tool"}})");
  EXPECT_EQ(error_of(unknown), unknown + ": arms.right.tool_link: \"x\" is not a known field");
  const std::string tool = write_description(
      "tool", R"("arms": {"right": {"tool": "right_hand"}, "left": {"tool": "left_tool"}})");
  EXPECT_NE(error_of(tool).find("robot/link: right_hand is missing (the tool point)"),
            std::string::npos)
      << error_of(tool);
  const std::string home = write_description(
      "home", R"("arms": {"right": {"tool": "right_tool", "home_rad": [0, 0, 3, 0, 0, 0]},
                          "left": {"tool": "left_tool"}})");
  EXPECT_EQ(error_of(home), home + ": arms.right.home_rad[2]: 3 is outside the joint's limits");
  const std::string length =
      write_description("length", R"("arms": {"right": {"tool": "right_tool", "lower_rad": [0, 0]},
                            "left": {"tool": "left_tool"}})");
  EXPECT_EQ(
      error_of(length),
      length + ": arms.right.lower_rad: [0,0] is not an array of 6 or 7 numbers (one per joint)");
  const std::string first = write_description(
      "first", R"("arms": {"right": {"tool": "right_tool", "first": "l_upper_arm"},
                           "left": {"tool": "left_tool"}})");
  EXPECT_NE(error_of(first).find("link[l_upper_arm]: is not on the path from 'base_link' to "
                                 "'right_tool'"),
            std::string::npos)
      << error_of(first);
  const std::string urdf = ::testing::TempDir() + "/nourdf.json";
  std::ofstream(urdf) << R"({"urdf": "no_such.urdf", )" << kArmsOk << "}";
  EXPECT_NE(error_of(urdf).find(urdf + ": urdf: \"no_such.urdf\" names a file that cannot be"),
            std::string::npos)
      << error_of(urdf);
  EXPECT_EQ(error_of(write_description("ok", kArmsOk)), "");
}

TEST(RobotDescription, Ur5ePairLoadsWithItsDhGeometry) {
  const RobotModel& m = ur5e();
  EXPECT_EQ(m.name(), "dual_ur5e");
  KinematicsWorkspace ws;
  for (Arm arm : kArms) {
    const ArmModel& a = m.arm(arm);
    const double side = arm == Arm::right ? -1 : 1;
    EXPECT_NEAR((a.shoulder - Vec3(0, 25 * side, 0)).norm(), 0, 1e-9);
    // Upper arm |a2| = 42.5 cm, forearm |a3| = 39.22 cm (Universal Robots' DH table).
    forward_kinematics(m, arm, a.home, ws);
    EXPECT_NEAR((ws.joint_positions[2] - ws.joint_positions[1]).norm(), 42.5, 1e-9);
    EXPECT_NEAR((ws.joint_positions[3] - ws.joint_positions[2]).norm(), 39.22, 1e-9);
    EXPECT_EQ(a.upper_arm_radius, 5.5);
    EXPECT_EQ(a.forearm_radius, 4.5);
    EXPECT_EQ(a.hand_radius, 4.5);
    EXPECT_EQ(a.joints[0].effort, 150);
    EXPECT_EQ(a.joints[5].effort, 28);
    EXPECT_EQ(a.lower[2], 0.05);  // the description's limits, not the URDF's +-2 pi
    // Home: in front of the body, above the table, tool axis down, within the limits.
    EXPECT_GT(ws.tool_position.x(), 20);
    EXPECT_GT(ws.tool_position.z(), -46 + 10);
    EXPECT_LT(std::acos(std::min(1.0, ws.tool_axis().dot(kToolDown))), 1e-3);
    EXPECT_TRUE(within_limits(m, arm, a.home));
    EXPECT_GT(ws.joint_positions[2].z(), ws.tool_position.z());  // elbow up
  }
}

// Off the elbow's stretched and folded ends and the wrist singularity (q5 = 0 or -pi).
JointVector random_reachable_ur5e(const RobotModel& m, Arm arm, std::mt19937& rng) {
  return test::random_reachable(m, arm, rng, 80, [](const JointVector& q) {
    return q[2] >= 0.3 && q[2] <= 2.6 && std::abs(std::sin(q[4])) >= 0.2;
  });
}

TEST(RobotDescription, Ur5eIkThenFkReturnsTheTarget) {
  std::mt19937 rng(5);
  KinematicsWorkspace ws;
  for (Arm arm : kArms) {
    double worst = 0;
    for (int n = 0; n < 500; ++n) {
      const JointVector q = random_reachable_ur5e(ur5e(), arm, rng);
      forward_kinematics(ur5e(), arm, q, ws);
      const ToolTarget target{ws.tool_position, ws.tool_axis()};
      const JointVector seed = test::random_configuration(ur5e(), arm, rng);
      const IkResult r = inverse_kinematics(ur5e(), arm, target, seed, ws);
      ASSERT_TRUE(r.success) << to_string(arm) << " #" << n << " error " << r.position_error
                             << " q " << q.transpose();
      forward_kinematics(ur5e(), arm, r.q, ws);
      const double error = (ws.tool_position - target.position).norm();
      worst = std::max(worst, error);
      EXPECT_LT(error, 0.1);  // 1 mm
      EXPECT_LT(std::acos(std::min(1.0, ws.tool_axis().dot(target.axis))), 1e-3);
      EXPECT_TRUE(within_limits(ur5e(), arm, r.q));
    }
    RecordProperty(std::string(to_string(arm)) + "_worst_error_cm", std::to_string(worst));
  }
}

}  // namespace
}  // namespace cogil

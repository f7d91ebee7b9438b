#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/test/paths.h"
#include "robot/robot_model.h"
#include "robot_test_util.h"

namespace cogil {
namespace {

std::string isac_text() {
  std::ifstream in(default_robot_urdf());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The InputError message of parsing `urdf`, or "" when it parses.
std::string parse_error(const std::string& urdf) {
  try {
    parse_robot_model(urdf, "bad.urdf");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(UrdfReader, ReadsIsacInCentimetres) {
  const RobotModel& model = test::isac();
  EXPECT_EQ(model.name(), "isac");
  for (Arm arm : kArms) {
    const ArmModel& a = model.arm(arm);
    const double side = arm == Arm::right ? -1 : 1;
    EXPECT_TRUE(a.shoulder.isApprox(Vec3(0, side * 25, 0))) << a.shoulder.transpose();
    EXPECT_NEAR(a.joints[2].origin.translation().z(), -44, 1e-9);  // upper arm, 0.44 m
    EXPECT_DOUBLE_EQ(a.upper_arm_radius, 6);                       // w2
    EXPECT_DOUBLE_EQ(a.forearm_radius, 5);                         // w3
    EXPECT_DOUBLE_EQ(a.hand_radius, 4);                            // we
    EXPECT_EQ(a.tool_link, arm == Arm::right ? "right_tool" : "left_tool");
    const WorkspaceParameters w = model.workspace(arm);
    EXPECT_NEAR(w.length_shoulder, 25, 1e-9);
    EXPECT_NEAR(w.length_arm, 44 + 44 + 18, 1e-9);
  }
}

TEST(UrdfReader, DefaultPathFollowsCogilData) {
  const char* old = std::getenv("COGIL_DATA");
  const std::string saved = old ? old : "";
  setenv("COGIL_DATA", "/somewhere", 1);
  EXPECT_EQ(default_robot_urdf(), "/somewhere/robot/isac.urdf");
  unsetenv("COGIL_DATA");
  EXPECT_EQ(default_robot_urdf(), test::source_dir() + "/data/robot/isac.urdf");
  if (old) setenv("COGIL_DATA", saved.c_str(), 1);
}

TEST(UrdfReader, RejectsMalformedFilesNamingTheElement) {
  const std::string good = isac_text();
  ASSERT_EQ(parse_error(good), "");

  const auto expect_error = [](const std::string& urdf, const std::string& part) {
    const std::string message = parse_error(urdf);
    EXPECT_NE(message.find("bad.urdf: "), std::string::npos) << message;
    EXPECT_NE(message.find(part), std::string::npos)
        << "'" << message << "' lacks '" << part << "'";
  };
  expect_error("<robot><link name='a'>", "bad.urdf: line");
  expect_error("<model/>", "robot: root element is missing");
  expect_error(replace(good, R"(<limit lower="0" upper="2.6" effort="50" velocity="2"/>)", ""),
               "joint[r_elbow]/limit: is missing");
  expect_error(replace(good, R"(<origin xyz="0 0 -0.44" rpy="0 0 0"/>)",
                       R"(<origin xyz="0 0 -0.4x" rpy="0 0 0"/>)"),
               "joint[r_elbow]/origin@xyz: '-0.4x' is not a finite number");
  expect_error(replace(good, R"(lower="0" upper="2.6")", R"(lower="2.6" upper="0")"),
               "joint[r_elbow]/limit: 2.600000..0.000000 is an empty range");
  expect_error(replace(good, R"(<geometry><cylinder radius="0.05" length="0.44"/></geometry>)",
                       R"(<geometry><box size="0.1 0.1 0.44"/></geometry>)"),
               "link[r_forearm]/collision/geometry/cylinder: is missing (the forearm's width)");
  expect_error(replace(good, R"(<joint name="l_wrist_pitch" type="revolute">)",
                       R"(<joint name="l_wrist_pitch" type="fixed">)"),
               "link[left_tool]: 5 revolute joints on its path from the root (expected 6 or 7)");
  expect_error(replace(good, R"(<joint name="r_elbow" type="revolute">)",
                       R"(<joint name="r_elbow" type="prismatic">)"),
               "joint[r_elbow]@type: prismatic is not supported");
  expect_error(replace(good, R"(<parent link="r_forearm"/>)", R"(<parent link="r_forarm"/>)"),
               "joint[r_wrist_roll]/parent@link: r_forarm is not a link");
  const std::string renamed =
      replace(good, R"(<child link="right_tool"/>)", R"(<child link="tip"/>)");
  expect_error(replace(renamed, R"(<link name="right_tool"/>)", R"(<link name="tip"/>)"),
               "robot/link: right_tool is missing (the tool point)");
}

TEST(UrdfReader, MissingFileNamesThePath) {
  try {
    read_robot_model("/nonexistent/isac.urdf");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/isac.urdf: cannot be opened");
  }
}

}  // namespace
}  // namespace cogil

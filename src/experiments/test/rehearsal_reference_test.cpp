// Speed work must not change what the executive decides (issue 18): every plan of Experiments 3A
// and 3B, on ISAC (with and without avoidance), the UR5e pair and the Panda pair, against the
// reference data/experiments/rehearsal_reference.json. Each case must keep its decision and every
// arm attempt (verdict, via point, link, what it hit, methods). The chosen joint path must end
// within 1e-3 rad of the reference's (stored to 1e-9) and put the tool within 0.05 cm of where
// the reference's puts it: the rehearsal's IK converges to 0.02 cm and 1e-4 rad, and the hand's
// roll, which the push leaves free, takes what is left. Measured with the rehearsal's first
// damping at 1e-4 (issue 18, eighth session): up to 1.7e-4 rad and 0.002 cm (0 at 1e-2). A refused
// plan's path is its last attempt's, up to the via point where it failed, where eq 76 may stop
// short of a target out of reach or (the Panda) anywhere along its self-motion, so within 1e-2 rad
// (measured: up to 4.6e-3 rad, the Panda's 3B-8a-4). COGIL_WRITE_REFERENCE=1 writes the reference
// instead (from the build being measured against: the reference was written by commit b34a655,
// before the speed work of issue 18's third session).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <vector>

#include "core/files.h"
#include "experiments/common.h"

namespace cogil {
namespace {

using namespace experiment;

constexpr double kJointTolerance = 1e-3, kToolTolerance = 0.05, kFailedPathTolerance = 1e-2;

struct Variant {
  const char* name;
  const char* robot;  // data/ path, or "" for ISAC
  bool avoiding;
};

constexpr Variant kVariants[] = {{"isac", "", false},
                                 {"isac avoiding", "", true},
                                 {"dual_ur5e", "robot/dual_ur5e.json", false},
                                 {"dual_panda", "robot/dual_panda.json", false}};

// An attempt as one line: "right verdict=collision_object via_point=42 link=end-effector ...".
std::string attempt_line(const Json& attempt) {
  const auto text = [](const Json& value) {
    if (value.is_string()) return value.get<std::string>();
    if (!value.is_array()) return value.dump();
    std::string joined;
    for (const Json& item : value) joined += (joined.empty() ? "" : ",") + item.get<std::string>();
    return joined;
  };
  std::string line = attempt.at("arm").get<std::string>();
  for (const auto& [key, value] : attempt.items())
    if (key != "arm" && key != "method") line += " " + key + "=" + text(value);
  return line;
}

Json plan_record(const std::string& id, const Plan& plan) {
  Json attempts = Json::array(), end = Json::array();
  for (const Json& a : attempts_json(plan)) attempts.push_back(attempt_line(a));
  if (!plan.joint_path.empty())
    for (int k = 0; k < plan.joint_path.back().size(); ++k)
      end.push_back(std::round(plan.joint_path.back()[k] * 1e9) / 1e9);
  return {
      {"id", id}, {"decision", decision_of(plan)}, {"attempts", attempts}, {"joint_path_end", end}};
}

// The tool point at the end of a stored joint path.
Vec3 tool_point(const RobotModel& robot, Arm arm, const Json& joints) {
  JointVector q = JointVector::Zero();
  for (std::size_t k = 0; k < joints.size(); ++k) q[static_cast<int>(k)] = joints[k].get<double>();
  KinematicsWorkspace ws;
  forward_kinematics(robot, arm, q, ws);
  return ws.tool_position;
}

// Every case of 3A (locations) and 3B (cases) planned as the experiments plan them.
Json plan_all(const RobotModel& robot, bool avoiding) {
  Json out = Json::array();
  for (const char* experiment : {"3a", "3b"}) {
    const std::string file = data_path(std::string("experiments/") + experiment + ".json");
    const Json data = read_json_file(file);
    const bool three_a = std::string(experiment) == "3a";
    const Json& cases = data.at(three_a ? "locations" : "cases");
    const std::vector<Scene> scenes = three_a ? scenes_3a(data, file) : scenes_3b(data, file);
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const std::string id =
          three_a ? "3A-" + std::to_string(i + 1) : cases[i].at("id").get<std::string>();
      out.push_back(plan_record(id, plan_push(robot, scenes[i], data, avoiding, true)));
    }
  }
  return out;
}

TEST(RehearsalReference, DecisionsAndAttemptsAreTheReferences) {
  const std::string path = data_path("experiments/rehearsal_reference.json");
  Json now = Json::object();
  std::vector<RobotModel> robots;
  for (const Variant& v : kVariants) {
    robots.push_back(read_robot_model(*v.robot ? data_path(v.robot) : default_robot_urdf()));
    now[v.name] = plan_all(robots.back(), v.avoiding);
  }
  if (const char* write = std::getenv("COGIL_WRITE_REFERENCE");
      write && std::string(write) == "1") {
    std::ofstream file(path);  // one case a line, so that a change shows as the cases it moved
    file << "{";
    for (const Variant& v : kVariants) {
      file << (&v == kVariants ? "" : ",") << "\n\"" << v.name << "\": [";
      for (std::size_t i = 0; i < now[v.name].size(); ++i)
        file << (i ? ",\n  " : "\n  ") << now[v.name][i].dump();
      file << "]";
    }
    file << "\n}\n";
    GTEST_SKIP() << "wrote " << path;
  }
  const Json reference = read_json_file(path);
  for (std::size_t n = 0; n < robots.size(); ++n) {
    const Variant& v = kVariants[n];
    const RobotModel& robot = robots[n];
    const Json& ref = reference.at(v.name);
    const Json& got = now.at(v.name);
    ASSERT_EQ(got.size(), ref.size()) << v.name;
    double worst_gap = 0, worst_joint = 0, worst_failed = 0;
    for (std::size_t i = 0; i < ref.size(); ++i) {
      const std::string where = std::string(v.name) + " " + ref[i].at("id").get<std::string>();
      EXPECT_EQ(got[i].at("decision"), ref[i].at("decision")) << where;
      EXPECT_EQ(got[i].at("attempts"), ref[i].at("attempts")) << where;
      const Json& a = got[i].at("joint_path_end");
      const Json& b = ref[i].at("joint_path_end");
      ASSERT_EQ(a.size(), b.size()) << where;
      const std::string decision = ref[i].at("decision").get<std::string>();
      const bool refused = decision == "refuse" || decision == "learn";
      double joint = 0;
      for (std::size_t k = 0; k < a.size(); ++k)
        joint = std::max(joint, std::abs(a[k].get<double>() - b[k].get<double>()));
      EXPECT_LT(joint, refused ? kFailedPathTolerance : kJointTolerance) << where;
      double& worst = refused ? worst_failed : worst_joint;
      worst = std::max(worst, joint);
      if (a.empty() || (decision != "right" && decision != "left")) continue;
      const Arm arm = decision == "right" ? Arm::right : Arm::left;
      const double gap = (tool_point(robot, arm, a) - tool_point(robot, arm, b)).norm();
      EXPECT_LT(gap, kToolTolerance) << where;
      worst_gap = std::max(worst_gap, gap);
    }
    std::cout << v.name << ": the chosen path's end within " << worst_joint
              << " rad (its tool point " << worst_gap
              << " cm), a refused plan's last attempt within " << worst_failed
              << " rad of the reference's\n";
  }
}

}  // namespace
}  // namespace cogil

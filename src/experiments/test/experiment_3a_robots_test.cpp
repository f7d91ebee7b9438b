// Experiment 3A on robots from descriptions (data/robot/dual_ur5e.json, six joints an arm;
// dual_panda.json, seven): not the dissertation's robot, so not its Table 6; what must hold on any
// robot is that the decision's chosen arm moves the box at least 5 cm in physics, that no
// approved arm touches anything there (no unsafe approval), and that a box beyond both arms is
// refused. The Panda's far row held that only once the joint loop became computed-torque
// (ExecutionOptions::computed_torque): under the plain PID its hand rang and met the box early.
#include <gtest/gtest.h>

#include "core/files.h"
#include "experiments/experiments.h"

namespace cogil {
namespace {

struct Described {
  const char* file;
  std::size_t locations;  // the first that must push or refuse as above
};

class Experiment3aRobot : public ::testing::TestWithParam<Described> {};

TEST_P(Experiment3aRobot, ChosenPushesMoveTheBoxInPhysics) {
  const RobotModel robot = read_robot_model(data_path(GetParam().file));
  const ExperimentReport r = experiment_3a(robot);
  ASSERT_EQ(r.rows.size(), 10u);
  std::string decisions;
  int pushes = 0;
  for (std::size_t k = 0; k < GetParam().locations; ++k) {
    const Json& row = r.rows[k];
    const std::string decision = row.at("decision").get<std::string>();
    decisions += decision + " ";
    for (const Json& t : row.at("trials")) {
      if (t.at("role").get<std::string>() != "chosen") continue;
      ++pushes;
      EXPECT_GE(t.at("displacement_along").get<double>(), 5.0) << row.dump();
      EXPECT_FALSE(t.at("early_target_contact").get<bool>()) << row.dump();
      EXPECT_FALSE(t.at("obstacle_contact").get<bool>()) << row.dump();
    }
  }
  EXPECT_GE(pushes, static_cast<int>(GetParam().locations) - 2);
  EXPECT_EQ(r.summary.at("unsafe_approvals").get<int>(), 0) << r.summary.dump();
  // Location 10, (70, 90): over a metre from the left shoulder, past either arm's reach hand-down.
  EXPECT_EQ(r.rows.back().at("decision").get<std::string>(), "refuse");
  RecordProperty("decisions", decisions);
}

INSTANTIATE_TEST_SUITE_P(Robots, Experiment3aRobot,
                         ::testing::Values(Described{"robot/dual_ur5e.json", 10},
                                           Described{"robot/dual_panda.json", 10}),
                         [](const auto& info) { return info.index == 0 ? "ur5e" : "panda"; });

}  // namespace
}  // namespace cogil

// Robots from descriptions (data/robot/dual_ur5e.json: six joints an arm; dual_panda.json: seven)
// in MuJoCo: the world is built from the description, agrees with its kinematics, takes its
// torques and masses from it, and a rehearsed reach-and-push moves the box in physics.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <map>
#include <random>

#include "core/files.h"
#include "execution/world.h"
#include "fixtures.h"
#include "robot/kinematics.h"

namespace cogil {
namespace {

struct Described {
  const char* file;
  int dof;
  double effort_first, effort_last;  // N m, the first and the last joint's
  double mass_b2;                    // kg, the link joint 2 moves
};

const Described kRobots[] = {{"robot/dual_ur5e.json", 6, 150, 28, 8.058},
                             {"robot/dual_panda.json", 7, 87, 12, 0.646926}};

class DescribedWorld : public ::testing::TestWithParam<Described> {
 protected:
  const RobotModel& robot() {
    static std::map<std::string, RobotModel> models;
    const std::string file = GetParam().file;
    if (!models.contains(file)) models.emplace(file, read_robot_model(data_path(file)));
    return models.at(file);
  }
};

const Box kBox{"box", Vec3(50, -35, -46), Vec3(18, 18, 12), "yellow"};

Scene scene_of(const Box& box) {
  Scene s;
  s.objects = {box};
  return s;
}

TEST_P(DescribedWorld, BuildsAndAgreesWithTheKinematics) {
  World world(robot(), scene_of(kBox), kBox);
  const mjModel* m = world.model();
  std::mt19937 rng(11);
  KinematicsWorkspace ws;
  for (Arm arm : kArms) {
    const ArmModel& a = robot().arm(arm);
    ASSERT_EQ(a.dof, GetParam().dof);
    for (int n = 0; n < 30; ++n) {
      JointVector q = JointVector::Zero();
      for (int i = 0; i < a.dof; ++i)
        q[i] = std::uniform_real_distribution<double>(a.lower[i], a.upper[i])(rng);
      world.set_arm(arm, q);
      forward_kinematics(robot(), arm, q, ws);
      EXPECT_LT((world.tool_point(arm) - ws.tool_position).norm(), 1e-6);
      EXPECT_LT((world.joint_angles(arm) - q).norm(), 1e-12);
    }
    EXPECT_DOUBLE_EQ(world.torque_limits(arm)[0], GetParam().effort_first);
    EXPECT_DOUBLE_EQ(world.torque_limits(arm)[a.dof - 1], GetParam().effort_last);
    // Masses from the URDF the description names.
    const std::string upper = std::string(to_string(arm)) + "_b2";
    EXPECT_DOUBLE_EQ(m->body_mass[mj_name2id(m, mjOBJ_BODY, upper.c_str())], GetParam().mass_b2);
  }
}

// Table 4's reaching and pushing right of `box` with the right arm, generated from home.
std::vector<BehaviorMotion> push_right(const RobotModel& robot, const Box& box) {
  Task task;
  task.target = box;
  task.direction = Direction::right;
  KinematicsWorkspace ws;
  forward_kinematics(robot, Arm::right, robot.arm(Arm::right).home, ws);
  return generate_motion({test::table4("reaching"), test::table4("pushing right")}, task,
                         ws.tool_position);
}

TEST_P(DescribedWorld, RehearsedPushMovesTheBoxInPhysics) {
  const std::vector<BehaviorMotion> motion = push_right(robot(), kBox);
  const Scene scene = scene_of(kBox);
  const Rehearsal r = rehearse(robot(), Arm::right, motion, scene, kBox);
  ASSERT_TRUE(r.ok()) << to_string(r.verdict) << " at " << r.behavior << " " << r.link;
  const ExecutionResult e = execute(robot(), scene, kBox, Arm::right, motion, r.joint_path);
  EXPECT_TRUE(e.success);
  EXPECT_GE(e.displacement_along, 5.0);
  EXPECT_FALSE(e.early_target_contact);
  RecordProperty("displacement_along_cm", std::to_string(e.displacement_along));
  RecordProperty("reach_error_cm", std::to_string(e.reach_error));
}

// The far reach of Experiment 3A's location 7 (70, 0): the hand stays within 2.5 cm of the
// commanded path under computed-torque control, and nearer than under the plain PID, whose gains
// from the mass matrix's diagonal at home let the Panda's coupled joints 1 and 3 ring.
TEST_P(DescribedWorld, ComputedTorqueTracksAFarReachBetterThanThePlainPid) {
  const Box far{"box", Vec3(70, 0, -46), Vec3(18, 18, 12), "yellow"};
  const std::vector<BehaviorMotion> motion = push_right(robot(), far);
  const Scene scene = scene_of(far);
  const Rehearsal r = rehearse(robot(), Arm::right, motion, scene, far);
  ASSERT_TRUE(r.ok()) << to_string(r.verdict) << " at " << r.behavior << " " << r.link;
  double worst[2] = {0, 0};
  for (int computed = 0; computed < 2; ++computed) {
    ExecutionOptions options;
    options.computed_torque = computed == 1;
    options.record_dt = 0.01;
    const ExecutionResult e =
        execute(robot(), scene, far, Arm::right, motion, r.joint_path, options);
    for (const ExecutionSample& s : e.samples)
      worst[computed] = std::max(worst[computed], (s.hand - s.commanded).norm());
    if (computed == 1) {
      EXPECT_TRUE(e.success) << to_json(e, false).dump();
    }
  }
  EXPECT_LT(worst[1], 2.5);
  EXPECT_LT(worst[1], worst[0]);
  RecordProperty("worst_tracking_pid_cm", std::to_string(worst[0]));
  RecordProperty("worst_tracking_computed_torque_cm", std::to_string(worst[1]));
}

INSTANTIATE_TEST_SUITE_P(Robots, DescribedWorld, ::testing::ValuesIn(kRobots),
                         [](const auto& info) { return info.index == 0 ? "ur5e" : "panda"; });

}  // namespace
}  // namespace cogil

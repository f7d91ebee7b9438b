#include <gtest/gtest.h>

#include "executive/executive.h"

namespace cogil {
namespace {

// A stored error over the arm's threshold (eq 29's error beyond what eq 30 can correct): the
// executive leaves that arm out and says why.
TEST(ExecutiveCompensator, AnArmOverItsThresholdIsNotUsed) {
  const RobotModel robot = read_robot_model(default_robot_urdf());
  const std::vector<Behavior> behaviors = table4_library();
  Scene scene;
  scene.objects.push_back({"box", Vec3(40, 0, -46), Vec3(18, 18, 12), "yellow"});
  const Command command = parse_command("push the box to the right");
  const Compensation off{Vec3(0, 13, 0), 12.0}, fine{Vec3(0, 0, 1), 12.0};

  const Plan usual = plan_task(behaviors, fine, {}, robot, scene, "s", command);
  EXPECT_EQ(usual.decision, Decision::right);

  const Plan left = plan_task(behaviors, off, {}, robot, scene, "s", command);
  ASSERT_EQ(left.attempts.size(), 2u);
  EXPECT_FALSE(left.attempts[0].rehearsal.ok());
  EXPECT_NE(left.attempts[0].skipped.find("threshold"), std::string::npos);
  EXPECT_TRUE(left.attempts[0].motion.empty());
  EXPECT_EQ(left.decision, Decision::left);
  EXPECT_NE(left.message.find("threshold"), std::string::npos) << left.message;

  const Plan refused = plan_task(behaviors, off, off, robot, scene, "s", command);
  EXPECT_EQ(refused.decision, Decision::refuse);
  EXPECT_NE(refused.message.find("Left arm: has a stored error of 13.0 cm"), std::string::npos)
      << refused.message;

  PlanOptions ignore;
  ignore.use_compensator = false;
  EXPECT_EQ(plan_task(behaviors, off, off, robot, scene, "s", command, ignore).decision,
            Decision::right);
}

}  // namespace
}  // namespace cogil

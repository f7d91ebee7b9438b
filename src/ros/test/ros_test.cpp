// The ROS 1 nodes with a real roscore on loopback: a command on /cogil/command yields a decision
// and, for an approved plan, a JointTrajectory that the simulated body executes, the box moving
// as in `cogil execute`. And a demonstration recorded as a rosbag teaches what its JSON does.
#include <gtest/gtest.h>

#include <fstream>
#include <mutex>
#include <optional>

#include "core/files.h"
#include "perception/objects.h"
#include "ros/nodes.h"
#include "ros/test/ros_fixture.h"
#include "teaching/teach.h"

namespace cogil {
namespace {

using namespace std::chrono_literals;

struct Dir {
  std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("cogil_ros_" + std::to_string(::getpid()));
  Dir() {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~Dir() { std::filesystem::remove_all(path); }
};

// Spins `node` until `done` or `timeout`.
template <class F>
bool spin_until(rosio::Node& node, F done, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!done() && std::chrono::steady_clock::now() < end) node.spin_once(0.01);
  return done();
}

// A library of `behaviors` and a scene file, a roscore on loopback, the executive and the body on
// them, and the test's own node.
struct ExecutiveAndBody {
  Dir dir;
  std::string library = (dir.path / "lib.db").string(),
              scene_file = (dir.path / "scene.json").string();
  std::optional<test::RosCore> core;
  std::optional<test::Child> executive, body;
  int argc = 1;
  char name[9] = "ros_test";
  char* argv[2] = {name, nullptr};
  std::optional<rosio::Node> node;

  ExecutiveAndBody(const std::vector<Behavior>& behaviors, const Scene& scene,
                   const std::string& node_name) {
    BehaviorLibrary(library).store_all(behaviors);
    std::ofstream(scene_file) << to_json(scene).dump();
    core.emplace(dir.path);
    executive.emplace(std::vector<std::string>{test::cogil_ros(), "executive", "--library", library,
                                               "--scene", scene_file},
                      (dir.path / "executive.log").string());
    body.emplace(std::vector<std::string>{test::cogil_ros(), "body", "--scene", scene_file},
                 (dir.path / "body.log").string());
    node.emplace(argc, argv, node_name);
  }
};

TEST(RosNodes, CommandToDecisionTrajectoryAndTheBoxMoving) {
  Scene scene;
  scene.objects.push_back({"box", Vec3(40, -40, -46), Vec3(18, 18, 12), "yellow"});
  ExecutiveAndBody nodes(table4_behaviors(), scene, "cogil_ros_test");
  const std::string &library = nodes.library, &scene_file = nodes.scene_file;
  rosio::Node& node = *nodes.node;
  std::vector<Json> decisions, results;
  std::vector<rosio::JointTrajectory> trajectories;
  node.subscribe_string("/cogil/decision",
                        [&](const std::string& s) { decisions.push_back(Json::parse(s)); });
  node.subscribe_string("/cogil/body/result",
                        [&](const std::string& s) { results.push_back(Json::parse(s)); });
  node.subscribe_trajectory("/cogil/right/joint_trajectory", [&](const rosio::JointTrajectory& t) {
    if (!t.times.empty()) trajectories.push_back(t);
  });
  std::vector<std::vector<rosio::Path>> rehearsed;
  node.subscribe_paths("/cogil/rehearsal",
                       [&](const std::vector<rosio::Path>& p) { rehearsed.push_back(p); });
  std::vector<std::string> state_names;
  std::vector<std::vector<double>> states;
  node.subscribe_joint_state([&](const std::vector<std::string>& n, const std::vector<double>& q) {
    state_names = n;
    states.push_back(q);
  });
  node.publish_string("/cogil/command", "");  // advertise
  // Both nodes are up (their latched "ready") and the executive listens to the command topic.
  ASSERT_TRUE(spin_until(
      node,
      [&] {
        return !decisions.empty() && !results.empty() && !states.empty() &&
               node.subscribers("/cogil/command") > 0;
      },
      20s))
      << "the nodes did not come up";
  std::this_thread::sleep_for(300ms);  // the trajectory topic's connection
  decisions.clear();
  results.clear();
  states.clear();

  node.publish_string("/cogil/command", "push the box to the right");
  ASSERT_TRUE(spin_until(
      node, [&] { return !results.empty(); }, 20s))
      << "no body result";
  ASSERT_EQ(decisions.size(), 1u);
  EXPECT_EQ(decisions[0]["decision"], "right");
  EXPECT_EQ(decisions[0]["trajectories"], Json::array({"right"}));
  ASSERT_EQ(trajectories.size(), 1u);
  const rosio::JointTrajectory& t = trajectories[0];
  EXPECT_EQ(t.joint_names,
            ros_nodes::joint_names(read_robot_model(default_robot_urdf()), Arm::right));
  ASSERT_GT(t.times.size(), 20u);
  for (std::size_t k = 1; k < t.times.size(); ++k) EXPECT_GE(t.times[k], t.times[k - 1]);

  // The box moved to the right (-y) as `cogil execute` moves it.
  ASSERT_FALSE(results[0].contains("error")) << results[0].dump();
  const Vec3 moved(results[0]["target_displacement"][0], results[0]["target_displacement"][1],
                   results[0]["target_displacement"][2]);
  const RobotModel robot = read_robot_model(default_robot_urdf());
  const Plan plan = plan_task(BehaviorLibrary(library), robot, scene, scene_file,
                              parse_command("push the box to the right"));
  const ExecutionResult direct = execute_plan(robot, scene, scene.objects[0], plan);
  EXPECT_LT(moved.y(), -5.0) << moved.transpose();
  EXPECT_NEAR(moved.y(), direct.target_displacement.y(), 1.0);
  EXPECT_NEAR(moved.x(), direct.target_displacement.x(), 1.0);

  // The rehearsed hand paths as markers: one line per behavior of the plan, in metres, the
  // points of the plan's motion.
  ASSERT_TRUE(spin_until(
      node, [&] { return !rehearsed.empty(); }, 5s))
      << "no /cogil/rehearsal markers";
  ASSERT_EQ(rehearsed.back().size(), plan.motion.size());
  for (std::size_t b = 0; b < plan.motion.size(); ++b) {
    const rosio::Path& path = rehearsed.back()[b];
    EXPECT_EQ(path.ns, plan.motion[b].behavior);
    const std::vector<Vec3>& points = plan.motion[b].trajectory.points;
    ASSERT_EQ(path.points.size(), points.size());
    for (std::size_t k = 0; k < points.size(); ++k)
      EXPECT_LT((Vec3(path.points[k][0], path.points[k][1], path.points[k][2]) * 100.0 - points[k])
                    .norm(),
                1e-3)
          << path.ns << " point " << k;
  }

  // /joint_states while the body ran: both arms' joints by the URDF's names; the right arm
  // moved, the idle left arm held its pose.
  std::vector<std::string> names = ros_nodes::joint_names(robot, Arm::right);
  const std::size_t n_right = names.size();
  for (const std::string& n : ros_nodes::joint_names(robot, Arm::left)) names.push_back(n);
  EXPECT_EQ(state_names, names);
  ASSERT_GT(states.size(), 10u);
  double right_travel = 0, left_travel = 0;
  for (const std::vector<double>& q : states) {
    ASSERT_EQ(q.size(), names.size());
    for (std::size_t j = 0; j < q.size(); ++j) {
      const double d = std::abs(q[j] - states.front()[j]);
      (j < n_right ? right_travel : left_travel) =
          std::max(j < n_right ? right_travel : left_travel, d);
    }
  }
  EXPECT_GT(right_travel, 0.1) << "rad";
  EXPECT_LT(left_travel, 0.05) << "rad";

  // An object the scene lacks: bad input, answered on /cogil/decision; nothing moves and the
  // executive goes on.
  decisions.clear();
  trajectories.clear();
  node.publish_string("/cogil/command", "push the ball to the right");
  ASSERT_TRUE(spin_until(
      node, [&] { return !decisions.empty(); }, 10s));
  ASSERT_TRUE(decisions[0].contains("error")) << decisions[0].dump();
  EXPECT_NE(decisions[0]["error"].get<std::string>().find("ball"), std::string::npos);
  spin_until(
      node, [] { return false; }, 300ms);
  EXPECT_TRUE(trajectories.empty());
  EXPECT_TRUE(nodes.executive->running());
  EXPECT_TRUE(nodes.body->running());
}

// The perception node publishes the scene it sees in an RGB-D view (as `cogil render` writes
// it); an executive started without a scene plans on that one.
TEST(RosNodes, PerceptionPublishesTheSceneTheExecutivePlansOn) {
  Dir dir;
  const std::string library = (dir.path / "lib.db").string(), view = (dir.path / "view").string();
  BehaviorLibrary(library).store_all(table4_behaviors());
  Scene scene;
  const Box box{"box", Vec3(40, -40, -46), Vec3(18, 18, 12), "yellow"};
  scene.objects.push_back(box);
  std::filesystem::create_directories(view);
  const Camera camera = default_camera();
  write_frame(render(scene, camera), view + "/rgb.png", view + "/depth.png");
  std::ofstream(view + "/camera.json") << to_json(camera).dump();

  test::RosCore core(dir.path);
  test::Child perception({test::cogil_ros(), "perception", "--view", view},
                         (dir.path / "perception.log").string());
  test::Child executive({test::cogil_ros(), "executive", "--library", library},
                        (dir.path / "executive.log").string());
  int argc = 1;
  char name[] = "ros_test";
  char* argv[] = {name, nullptr};
  rosio::Node node(argc, argv, "cogil_ros_perception_test");
  std::optional<Scene> seen;
  std::vector<Json> decisions;
  node.subscribe_string("/cogil/scene", [&](const std::string& text) {
    seen = parse_scene(Json::parse(text), "/cogil/scene");
  });
  node.subscribe_string("/cogil/decision",
                        [&](const std::string& s) { decisions.push_back(Json::parse(s)); });
  node.publish_string("/cogil/command", "");  // advertise
  ASSERT_TRUE(spin_until(
      node, [&] { return seen && !decisions.empty() && node.subscribers("/cogil/command") > 0; },
      20s))
      << "the nodes did not come up";
  ASSERT_EQ(seen->objects.size(), 1u);
  const Box& found = seen->objects[0];
  EXPECT_EQ(found.name, "box");
  EXPECT_EQ(found.color, box.color);
  EXPECT_LT((found.position.head<2>() - box.position.head<2>()).norm(), 2.0)
      << found.position.transpose() << " cm";

  std::this_thread::sleep_for(300ms);
  decisions.clear();
  node.publish_string("/cogil/command", "push the box to the right");
  ASSERT_TRUE(spin_until(
      node, [&] { return !decisions.empty(); }, 20s))
      << "no decision";
  ASSERT_FALSE(decisions[0].contains("error")) << decisions[0].dump();
  EXPECT_EQ(decisions[0]["decision"], "right");
  EXPECT_TRUE(perception.running());
}

// A grasp across the nodes: with "lifting" taught to start from an object in hand, "lift the
// yo-yo" is reaching, grasping, lifting. The executive publishes the right gripper's closure on
// its own trajectory topic; the body closes the gripper on the toy and lifts it 15 cm, as
// `cogil execute` does.
TEST(RosNodes, TheGripperTrajectoryLetsTheBodyLiftWhatItGrasps) {
  std::vector<Behavior> behaviors = table4_behaviors();
  for (Behavior& b : behaviors)
    if (b.name == "lifting") b.pre = Condition::object_in_hand;
  Scene scene;
  scene.objects.push_back({"yo-yo", Vec3(40, -30, -46), Vec3(6, 4, 6), "red"});
  ExecutiveAndBody nodes(behaviors, scene, "cogil_ros_gripper_test");
  const std::string &library = nodes.library, &scene_file = nodes.scene_file;
  rosio::Node& node = *nodes.node;
  std::vector<Json> decisions, results;
  std::vector<rosio::JointTrajectory> grippers;
  node.subscribe_string("/cogil/decision",
                        [&](const std::string& s) { decisions.push_back(Json::parse(s)); });
  node.subscribe_string("/cogil/body/result",
                        [&](const std::string& s) { results.push_back(Json::parse(s)); });
  node.subscribe_trajectory("/cogil/right/gripper_trajectory",
                            [&](const rosio::JointTrajectory& t) {
                              if (!t.times.empty()) grippers.push_back(t);
                            });
  node.publish_string("/cogil/command", "");  // advertise
  ASSERT_TRUE(spin_until(
      node,
      [&] {
        return !decisions.empty() && !results.empty() && node.subscribers("/cogil/command") > 0;
      },
      20s))
      << "the nodes did not come up";
  std::this_thread::sleep_for(300ms);
  decisions.clear();
  results.clear();

  node.publish_string("/cogil/command", "lift the yo-yo");
  ASSERT_TRUE(spin_until(
      node, [&] { return !results.empty() && !grippers.empty(); }, 20s))
      << "no body result";
  ASSERT_EQ(decisions.size(), 1u);
  EXPECT_EQ(decisions[0]["decision"], "right");
  const rosio::JointTrajectory& g = grippers[0];
  EXPECT_EQ(g.joint_names, std::vector<std::string>{"right_gripper"});
  ASSERT_GT(g.times.size(), 2u);
  EXPECT_EQ(g.positions.front()[0], 0.0);  // open as it reaches
  EXPECT_EQ(g.positions.back()[0], 1.0);   // closed as it lifts
  const GripperReference closure = ros_nodes::gripper_from_message(Arm::right, g);
  EXPECT_EQ(closure.times().size(), g.times.size());

  ASSERT_FALSE(results[0].contains("error")) << results[0].dump();
  EXPECT_EQ(results[0]["grasped"], Json::array({"right"}));
  const RobotModel robot = read_robot_model(default_robot_urdf());
  const Plan plan = plan_task(BehaviorLibrary(library), robot, scene, scene_file,
                              parse_command("lift the yo-yo"));
  const ExecutionResult direct = execute_plan(robot, scene, scene.objects[0], plan);
  ASSERT_TRUE(direct.grasped);
  EXPECT_NEAR(results[0]["target_displacement"][2].get<double>(), direct.target_displacement.z(),
              1.0);
  EXPECT_GT(results[0]["target_rise"].get<double>(), 12.0);

  // A gripper trajectory that is not a gripper's: bad input, named; the body goes on.
  rosio::JointTrajectory bad = g;
  bad.positions[0] = {2.0};
  EXPECT_THROW(ros_nodes::gripper_from_message(Arm::right, bad), InputError);
  bad = g;
  bad.joint_names = {"left_gripper"};
  EXPECT_THROW(ros_nodes::gripper_from_message(Arm::right, bad), InputError);
  EXPECT_TRUE(nodes.body->running());
}

TEST(RosBag, ABagOfADemonstrationTeachesTheSameFeaturesAsItsJson) {
  Dir dir;
  std::vector<DemonstrationFile> from_json, from_bag;
  for (const auto& e : std::filesystem::directory_iterator(data_path("demos/pushing_right"))) {
    if (e.path().extension() != ".json") continue;
    from_json.push_back(read_demonstration_file(e.path().string()));
    const std::string bag = (dir.path / (e.path().stem().string() + ".bag")).string();
    ros_nodes::write_demonstration_bag(bag, "/cogil/demonstration", from_json.back().demonstration);
    from_bag.push_back({bag, ros_nodes::read_demonstration_bag(bag, "/cogil/demonstration")});
    const Demonstration &a = from_json.back().demonstration, &b = from_bag.back().demonstration;
    ASSERT_EQ(a.samples.size(), b.samples.size());
    for (std::size_t k = 0; k < a.samples.size(); ++k) {
      EXPECT_NEAR(a.samples[k].t - a.samples[0].t, b.samples[k].t, 1e-6);
      EXPECT_LT((a.samples[k].hand - b.samples[k].hand).norm(), 1e-9);
      EXPECT_EQ(a.samples[k].grip, b.samples[k].grip);
    }
    EXPECT_EQ(a.target.end, b.target.end);
    EXPECT_EQ(a.behavior, b.behavior);
  }
  ASSERT_GE(from_json.size(), 2u);
  const Lesson j = learn_behavior("pushing right", from_json, table4_behaviors());
  const Lesson b = learn_behavior("pushing right", from_bag, table4_behaviors());
  EXPECT_EQ(to_json(j, false)["features"], to_json(b, false)["features"]);
  EXPECT_EQ(j.features.post, b.features.post);
  const Json sj = scores_json(j.scores), sb = scores_json(b.scores);
  for (const auto& [key, value] : sj.items()) {
    if (!value.is_array()) continue;
    for (std::size_t i = 0; i < value.size(); ++i)
      EXPECT_NEAR(value[i].get<double>(), sb[key][i].get<double>(), 1e-6) << key;
  }

  // The same through the program: demo-to-bag, then bag-to-demo.
  const std::string bag = (dir.path / "cli.bag").string(), back = (dir.path / "back.json").string();
  ASSERT_EQ(
      std::system(
          (test::cogil_ros() + " demo-to-bag " + from_json[0].path + " --out " + bag).c_str()),
      0);
  ASSERT_EQ(std::system((test::cogil_ros() + " bag-to-demo " + bag + " --out " + back).c_str()), 0);
  EXPECT_EQ(read_demonstration(back).samples.size(), from_json[0].demonstration.samples.size());
  EXPECT_NE(
      std::system(
          (test::cogil_ros() + " bag-to-demo " + back + " --out " + bag + " 2>/dev/null").c_str()),
      0);
}

}  // namespace
}  // namespace cogil

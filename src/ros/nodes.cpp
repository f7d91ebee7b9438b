#include "ros/nodes.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <thread>

#include "core/error.h"
#include "core/files.h"
#include "execution/arm_control.h"
#include "executive/plan_report.h"
#include "language/command.h"
#include "perception/objects.h"

namespace cogil::ros_nodes {
namespace {

constexpr double kCm = 0.01;  // ROS works in metres (REP 103)
int index(Arm arm) {
  return arm == Arm::right ? 0 : 1;
}

// "/cogil/<arm>/<name>": an arm's joint_trajectory or gripper_trajectory.
std::string arm_topic(Arm arm, const std::string& name) {
  return "/cogil/" + std::string(to_string(arm)) + "/" + name;
}

RobotModel robot_of(const NodeOptions& o) {
  return read_robot_model(o.robot.empty() ? default_robot_urdf() : o.robot);
}

}  // namespace

std::vector<std::string> joint_names(const RobotModel& robot, Arm arm) {
  std::vector<std::string> names;
  const ArmModel& a = robot.arm(arm);
  for (int i = 0; i < a.dof; ++i) names.push_back(a.joints[i].name);
  return names;
}

rosio::JointTrajectory to_message(const RobotModel& robot, Arm arm, const JointReference& ref,
                                  double stamp) {
  rosio::JointTrajectory m;
  m.stamp = stamp;
  m.frame_id = "base";
  m.joint_names = joint_names(robot, arm);
  for (std::size_t k = 0; k < ref.times().size(); ++k) {
    m.times.push_back(ref.times()[k]);
    const JointVector& q = ref.knots()[k];
    m.positions.emplace_back(q.data(), q.data() + robot.arm(arm).dof);
  }
  return m;
}

std::pair<Arm, JointReference> from_message(const RobotModel& robot,
                                            const rosio::JointTrajectory& m) {
  const std::string where = "JointTrajectory";
  std::optional<Arm> arm;
  for (Arm a : kArms)
    if (m.joint_names == joint_names(robot, a)) arm = a;
  if (!arm)
    throw_input_error(where, "joint_names", m.joint_names.empty() ? "" : m.joint_names.front(),
                      "are not one arm's joints in the URDF's order");
  if (m.times.empty()) throw_input_error(where, "points", "", "is empty");
  JointReference ref;
  for (std::size_t k = 0; k < m.times.size(); ++k) {
    const std::string p = "points[" + std::to_string(k) + "]";
    const std::size_t n = m.joint_names.size();
    if (m.positions[k].size() != n)
      throw_input_error(where, p + ".positions", std::to_string(m.positions[k].size()),
                        "values for " + std::to_string(n) + " joints");
    JointVector q = JointVector::Zero();
    for (std::size_t i = 0; i < n; ++i) q[static_cast<int>(i)] = m.positions[k][i];
    if (!q.allFinite() || !std::isfinite(m.times[k]) || (k > 0 && m.times[k] < m.times[k - 1]))
      throw_input_error(where, p, std::to_string(m.times[k]), "is not finite or goes back in time");
    ref.add(m.times[k], q);
  }
  return {*arm, ref};
}

std::string gripper_joint(Arm arm) {
  return std::string(to_string(arm)) + "_gripper";
}

rosio::JointTrajectory to_message(Arm arm, const GripperReference& ref, double stamp) {
  rosio::JointTrajectory m;
  m.stamp = stamp;
  m.frame_id = "base";
  m.joint_names = {gripper_joint(arm)};
  for (std::size_t k = 0; k < ref.times().size(); ++k) {
    m.times.push_back(ref.times()[k]);
    m.positions.push_back({ref.closures()[k]});
  }
  return m;
}

GripperReference gripper_from_message(Arm arm, const rosio::JointTrajectory& m) {
  const std::string where = "JointTrajectory";
  if (m.joint_names != std::vector<std::string>{gripper_joint(arm)})
    throw_input_error(where, "joint_names", m.joint_names.empty() ? "" : m.joint_names.front(),
                      "is not " + gripper_joint(arm));
  if (m.times.empty()) throw_input_error(where, "points", "", "is empty");
  GripperReference ref;
  for (std::size_t k = 0; k < m.times.size(); ++k) {
    const std::string p = "points[" + std::to_string(k) + "]";
    if (m.positions[k].size() != 1)
      throw_input_error(where, p + ".positions", std::to_string(m.positions[k].size()),
                        "values for 1 gripper joint");
    const double c = m.positions[k][0];
    if (!(c >= 0 && c <= 1))
      throw_input_error(where, p + ".positions[0]", std::to_string(c), "is not in [0, 1]");
    if (!std::isfinite(m.times[k]) || (k > 0 && m.times[k] < m.times[k - 1]))
      throw_input_error(where, p, std::to_string(m.times[k]), "is not finite or goes back in time");
    ref.add(m.times[k], c);
  }
  return ref;
}

BodyRun follow(const RobotModel& robot, const Scene& scene, const Box& target,
               const std::array<JointReference, 2>& refs,
               const std::array<GripperReference, 2>& grippers, const ExecutionOptions& options,
               double state_dt, const std::function<void(const World&)>& on_state) {
  World world(robot, scene, target, options.world);
  JointVector q, qd;
  double end = 0;
  for (Arm arm : kArms) {
    const JointReference& r = refs[index(arm)];
    world.set_arm(arm, r.empty() ? robot.arm(arm).home : r.knots().front());
    end = std::max(end, r.end_time());
  }
  world.check_start_clear();
  ArmControl control(world, options.control_bandwidth_hz, options.computed_torque);
  std::array<JointReference, 2> hold;
  for (Arm arm : kArms) hold[index(arm)].add(0, world.joint_angles(arm));
  BodyRun run;
  run.target_start = world.target_position();
  const double t_end = end + options.final_time;
  double next_state = 0;
  while (world.time() < t_end) {
    const double t = world.time();
    if (on_state && t >= next_state) {
      on_state(world);
      next_state += state_dt;
    }
    for (Arm arm : kArms) {
      // The executor's gripper (World::grip): closing within grip_reach of a box takes hold of the
      // nearest, opening lets it go.
      const GripperReference& g = grippers[index(arm)];
      const double closure = g.empty() ? 0 : g.at(t);
      if (closure > 0.5 && world.held_by(arm) < 0) {
        const int box = world.nearest_box(arm, options.grip_reach);
        if (box >= 0) world.grip(arm, box);
        run.grasped[index(arm)] = run.grasped[index(arm)] || box >= 0;
      } else if (closure < 0.5 && world.held_by(arm) >= 0) {
        world.release(arm);
      }
      const JointReference& r = refs[index(arm)].empty() ? hold[index(arm)] : refs[index(arm)];
      r.evaluate(t, q, qd);
      world.set_torques(
          arm, control.torques(world, arm, q, qd, world.joint_angles(arm), options.world.timestep));
    }
    world.step();
    run.target_rise = std::max(run.target_rise, world.target_position().z() - run.target_start.z());
  }
  if (on_state) on_state(world);
  run.target_end = world.target_position();
  run.sim_time = world.time();
  return run;
}

void run_executive(rosio::Node& node, const NodeOptions& options) {
  const RobotModel robot = robot_of(options);
  std::optional<Scene> scene;
  if (!options.scene.empty()) scene = read_scene(options.scene);
  BehaviorLibrary(options.library);  // a bad library is bad input before serving
  node.subscribe_string("/cogil/scene", [&](const std::string& text) {
    try {
      if (options.scene.empty()) scene = parse_scene(Json::parse(text), "/cogil/scene");
    } catch (const std::exception& e) {
      std::cerr << "executive: /cogil/scene: " << e.what() << "\n";
    }
  });
  node.subscribe_string("/cogil/command", [&](const std::string& text) {
    Json report;
    try {
      if (!scene) throw_input_error("/cogil/scene", "", "", "has not been published yet");
      const Plan plan =
          plan_task(BehaviorLibrary(options.library), robot, *scene,
                    options.scene.empty() ? "/cogil/scene" : options.scene, parse_command(text));
      report = plan_json(plan);
      struct ArmTrajectories {
        Arm arm;
        rosio::JointTrajectory joints, gripper;
      };
      std::vector<ArmTrajectories> out;
      std::vector<rosio::Path> paths;
      if (plan.decision != Decision::learn && plan.decision != Decision::refuse) {
        const PlanSchedule schedule = plan_schedule(robot, plan);
        const double stamp = node.now();
        Json arms = Json::array();
        for (Arm arm : kArms) {
          bool moves = false;
          for (Arm a : plan.motion_arms) moves = moves || a == arm;
          for (const GoalPlan& g : plan.goals) moves = moves || g.arm == arm;
          if (!moves) continue;
          out.push_back({arm, to_message(robot, arm, schedule.joints[index(arm)], stamp),
                         to_message(arm, schedule.grippers[index(arm)], stamp)});
          arms.push_back(to_string(arm));
        }
        report["trajectories"] = arms;
        for (std::size_t b = 0; b < plan.motion.size(); ++b) {
          rosio::Path p;
          p.ns = plan.motion[b].behavior;
          p.id = static_cast<int>(b);
          p.rgb = b < plan.motion_arms.size() && plan.motion_arms[b] == Arm::left
                      ? std::array<float, 3>{0.1f, 0.4f, 1}
                      : std::array<float, 3>{1, 0.3f, 0.1f};
          for (const Vec3& v : plan.motion[b].trajectory.points)
            p.points.push_back({v.x() * kCm, v.y() * kCm, v.z() * kCm});
          paths.push_back(p);
        }
      }
      node.publish_string("/cogil/decision", report.dump(), true);
      // The grippers before the arms: the body runs a plan 50 ms after its first arm trajectory.
      for (const ArmTrajectories& t : out)
        node.publish_trajectory(arm_topic(t.arm, "gripper_trajectory"), t.gripper);
      for (const ArmTrajectories& t : out)
        node.publish_trajectory(arm_topic(t.arm, "joint_trajectory"), t.joints);
      if (!paths.empty()) node.publish_paths("/cogil/rehearsal", paths);
    } catch (const InputError& e) {
      std::cerr << "executive: " << e.what() << "\n";
      node.publish_string("/cogil/decision", Json{{"error", e.what()}}.dump(), true);
    }
  });
  // Advertise the outputs before the first command so that subscribers are connected.
  node.publish_string("/cogil/decision", Json{{"ready", true}}.dump(), true);  // latched
  for (Arm arm : kArms) {
    node.publish_trajectory(arm_topic(arm, "joint_trajectory"), {});
    node.publish_trajectory(arm_topic(arm, "gripper_trajectory"), {});
  }
  while (node.ok()) node.spin_once(0.05);
}

void run_body(rosio::Node& node, const NodeOptions& options) {
  const RobotModel robot = robot_of(options);
  const Scene scene = read_scene(options.scene);
  if (scene.objects.empty()) throw_input_error(options.scene, "objects", "", "is empty");
  struct Pending {
    std::array<JointReference, 2> joints;
    std::array<GripperReference, 2> grippers;
    bool arms = false;  // an arm trajectory has come (a gripper alone does not start a run)
  };
  std::map<double, Pending> pending;  // by header stamp
  double first_arrival = 0;
  for (Arm side : kArms) {
    node.subscribe_trajectory(arm_topic(side, "joint_trajectory"),
                              [&](const rosio::JointTrajectory& m) {
                                if (m.times.empty()) return;  // the executive's advertisement
                                try {
                                  auto [arm, ref] = from_message(robot, m);
                                  Pending& p = pending[m.stamp];
                                  if (!p.arms) first_arrival = node.now();
                                  p.joints[index(arm)] = ref;
                                  p.arms = true;
                                } catch (const InputError& e) {
                                  std::cerr << "body: " << e.what() << "\n";
                                }
                              });
    node.subscribe_trajectory(
        arm_topic(side, "gripper_trajectory"), [&, side](const rosio::JointTrajectory& m) {
          if (m.times.empty()) return;
          try {
            pending[m.stamp].grippers[index(side)] = gripper_from_message(side, m);
          } catch (const InputError& e) {
            std::cerr << "body: " << e.what() << "\n";
          }
        });
  }
  std::vector<std::string> names = joint_names(robot, Arm::right);
  for (const std::string& n : joint_names(robot, Arm::left)) names.push_back(n);
  // The arms' last state (home until a trajectory has run), published at 10 Hz while idle, as a
  // controller's /joint_states always is.
  std::vector<double> last_q, zero_qd(names.size(), 0.0);
  for (Arm arm : kArms) {
    const ArmModel& a = robot.arm(arm);
    last_q.insert(last_q.end(), a.home.data(), a.home.data() + a.dof);
  }
  auto publish_state = [&](const World& world) {
    std::vector<double> q, qd;
    for (Arm arm : kArms) {
      const JointVector a = world.joint_angles(arm), v = world.joint_velocities(arm);
      const int n = robot.arm(arm).dof;
      q.insert(q.end(), a.data(), a.data() + n);
      qd.insert(qd.end(), v.data(), v.data() + n);
    }
    node.publish_joint_state(names, q, qd);
    last_q = q;
  };
  node.publish_joint_state(names, last_q, zero_qd);  // advertises /joint_states
  node.publish_string("/cogil/body/result", Json{{"ready", true}}.dump(), true);  // latched
  const auto wall0 = std::chrono::steady_clock::now();
  auto idle_state = wall0;
  while (node.ok()) {
    node.spin_once(0.01);
    if (std::chrono::steady_clock::now() - idle_state > std::chrono::milliseconds(100)) {
      idle_state = std::chrono::steady_clock::now();
      node.publish_joint_state(names, last_q, zero_qd);
    }
    // Both arms of one plan share a stamp: wait 50 ms after the first for the other.
    if (pending.empty() || !pending.begin()->second.arms || node.now() - first_arrival < 0.05)
      continue;
    const Pending run_of = pending.begin()->second;
    pending.erase(pending.begin());
    const Box& target = scene.objects.front();
    try {
      const auto start = std::chrono::steady_clock::now();
      const BodyRun run =
          follow(robot, scene, target, run_of.joints, run_of.grippers, ExecutionOptions{}, 0.02,
                 [&](const World& world) {
                   publish_state(world);
                   if (options.realtime > 0)
                     std::this_thread::sleep_until(
                         start + std::chrono::duration<double>(world.time() / options.realtime));
                 });
      const Vec3 moved = run.target_end - run.target_start;
      Json grasped = Json::array();
      for (Arm arm : kArms)
        if (run.grasped[index(arm)]) grasped.push_back(to_string(arm));
      node.publish_string(
          "/cogil/body/result",
          Json{{"target", target.name},
               {"target_start", to_json(run.target_start)},
               {"target_end", to_json(run.target_end)},
               {"target_displacement", to_json(moved)},
               {"target_rise", run.target_rise},
               {"grasped", grasped},
               {"sim_time", run.sim_time},
               {"wall_time",
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()}}
              .dump(),
          true);
    } catch (const std::exception& e) {
      std::cerr << "body: " << e.what() << "\n";
      node.publish_string("/cogil/body/result", Json{{"error", e.what()}}.dump(), true);
    }
  }
  (void)wall0;
}

void run_perception(rosio::Node& node, const NodeOptions& options) {
  const Camera camera = read_camera(options.view + "/camera.json");
  const std::string rgb = options.view + "/rgb.png";
  const Scene seen =
      to_scene(perceive(read_frame(rgb, options.view + "/depth.png"), camera, {}, rgb));
  if (seen.objects.empty()) throw_input_error(rgb, "", "", "shows no object to manipulate");
  node.publish_string("/cogil/scene", to_json(seen).dump(), true);
  while (node.ok()) node.spin_once(0.1);
}

void write_demonstration_bag(const std::string& path, const std::string& prefix,
                             const Demonstration& demonstration) {
  Json info = to_json(demonstration);
  info.erase("samples");
  rosio::BagDemonstration bag;
  bag.info_json = info.dump();
  for (const Sample& s : demonstration.samples)
    bag.samples.push_back(
        {s.t, {s.hand.x() * kCm, s.hand.y() * kCm, s.hand.z() * kCm}, s.grip != 0});
  rosio::write_bag(path, prefix, bag);
}

Demonstration read_demonstration_bag(const std::string& path, const std::string& prefix) {
  rosio::BagDemonstration bag;
  try {
    bag = rosio::read_bag(path, prefix);
  } catch (const std::exception& e) {
    throw_input_error(path, "", "", std::string("is not a readable bag: ") + e.what());
  }
  if (bag.info_json.empty())
    throw_input_error(path, prefix + "/info", "", "is missing (std_msgs/String, the JSON fields)");
  if (bag.samples.empty())
    throw_input_error(path, prefix + "/hand", "", "has no geometry_msgs/PointStamped messages");
  Json json = Json::parse(bag.info_json, nullptr, false);
  if (json.is_discarded() || !json.is_object())
    throw_input_error(path, prefix + "/info", bag.info_json.substr(0, 40), "is not a JSON object");
  json["samples"] = Json::array();
  for (const rosio::BagSample& s : bag.samples)
    json["samples"].push_back({{"t", s.t},
                               {"hand", {s.hand_m[0] / kCm, s.hand_m[1] / kCm, s.hand_m[2] / kCm}},
                               {"grip", s.grip ? 1 : 0}});
  return parse_demonstration(json, path);
}

}  // namespace cogil::ros_nodes

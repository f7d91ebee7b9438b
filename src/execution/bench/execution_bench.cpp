// A push of Experiment 3A's location 1 in the physics simulation: wall time per push and the
// real-time factor (simulated seconds per wall second; the target is >= 20).
#include <benchmark/benchmark.h>

#include "execution/executor.h"
#include "memory/library.h"
#include "motion/task.h"

namespace cogil {
namespace {

struct Setup {
  RobotModel robot = read_robot_model(default_robot_urdf());
  Box box{"box", Vec3(40, -40, -46), Vec3(18, 18, 12), "yellow"};
  Scene scene;
  std::vector<BehaviorMotion> motion;
  Rehearsal rehearsal;

  Setup() {
    scene.objects = {box};
    std::vector<Behavior> sequence;
    for (const Behavior& b : table4_behaviors())
      if (b.name == "reaching" || b.name == "pushing right") sequence.push_back(b);
    Task task;
    task.target = box;
    task.direction = Direction::right;
    KinematicsWorkspace ws;
    forward_kinematics(robot, Arm::right, robot.arm(Arm::right).home, ws);
    motion = generate_motion(sequence, task, ws.tool_position);
    rehearsal = rehearse(robot, Arm::right, motion, scene, box);
  }
};

void BM_PushRight(benchmark::State& state) {
  static const Setup s;
  ExecutionOptions options;
  options.record_dt = 0;
  double sim = 0, wall = 0, moved = 0;
  for (auto _ : state) {
    const ExecutionResult r =
        execute(s.robot, s.scene, s.box, Arm::right, s.motion, s.rehearsal.joint_path, options);
    sim += r.sim_time;
    wall += r.wall_time;
    moved = -r.target_displacement.y();
  }
  state.counters["sim_s"] = sim / state.iterations();
  state.counters["real_time_factor"] = sim / wall;
  state.counters["displacement_cm"] = moved;
}
BENCHMARK(BM_PushRight)->Unit(benchmark::kMillisecond);

void BM_BuildWorld(benchmark::State& state) {
  static const Setup s;
  for (auto _ : state) benchmark::DoNotOptimize(World(s.robot, s.scene, s.box));
}
BENCHMARK(BM_BuildWorld)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace cogil

// The central executive's planning time for a command with one goal and for one with two goals
// (both arms generated, rehearsed against the scene and against each other) and for the arms'
// rehearsal alone.
#include <benchmark/benchmark.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "core/beside.h"
#include "core/files.h"
#include "core/json_field.h"
#include "executive/executive.h"
#include "robot/test/robot_test_util.h"

// Every heap allocation of this program is counted, so that a benchmark can report how many
// one iteration makes (issue 18: none on the per-command path is the goal).
namespace {
std::atomic<long> allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
// GCC 12 takes the free() of a replaced operator new's block for a mismatch.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
#pragma GCC diagnostic pop

namespace cogil {
namespace {

// Allocations per iteration since `before`, as the benchmark's counter "allocations".
void count_allocations(benchmark::State& state, long before) {
  state.counters["allocations"] =
      static_cast<double>(allocations.load() - before) / static_cast<double>(state.iterations());
}

std::vector<Behavior> behaviors() {
  std::vector<Behavior> all(2);
  all[0].name = kStarting;
  all[1].name = kEnding;
  all[1].pre = Condition::terminal;
  for (const Behavior& b : table4_behaviors()) all.push_back(b);
  return all;
}

Scene two_objects() {
  Scene scene;
  scene.objects.push_back({"box", Vec3(45, -30, -46), Vec3(18, 18, 12), "yellow"});
  scene.objects.push_back({"ball", Vec3(45, 30, -46), Vec3(10, 10, 10), "red"});
  return scene;
}

// A push of a box in front of the robot, which the right arm passes, planned on `all`.
void plan_push_right(benchmark::State& state, const std::vector<Behavior>& all) {
  Scene scene;
  scene.objects.push_back({"box", Vec3(40, 0, -46), Vec3(18, 18, 12), "yellow"});
  const Command command = parse_command("push the box to the right");
  Plan plan;
  const long before = allocations.load();
  for (auto _ : state) {
    plan = plan_task(all, {}, {}, test::isac(), scene, "scene.json", command);
    benchmark::DoNotOptimize(plan);
  }
  count_allocations(state, before);
  if (plan.decision != Decision::right) state.SkipWithError(to_string(plan.decision));
}

// `cogil bench`'s plan_us.
void BM_PlanOneGoal(benchmark::State& state) {
  plan_push_right(state, table4_library());
}
BENCHMARK(BM_PlanOneGoal)->Unit(benchmark::kMicrosecond);

// The same plan with a learned reach: "reaching" holds a DMP (and its JSON, as a taught library
// stores it), as a library filled by `cogil teach` does.
void BM_PlanOneGoalLearnedReach(benchmark::State& state) {
  auto all = table4_library();
  Trajectory demo;
  for (int k = 0; k <= 100; ++k) {
    const double s = k / 100.0, m = s * s * (3 - 2 * s);
    demo.push_back(s, Vec3(20, -30, -20) + m * Vec3(20, 30, -20), 0);
  }
  for (Behavior& b : all)
    if (b.name == "reaching") {
      b.models.dmp = learn_dmp(demo);
      b.original_model = to_json(*b.models.dmp).dump();
      b.source = "observation";
      b.created = "2026-12-18T00:00:00Z";
    }
  plan_push_right(state, all);
}
BENCHMARK(BM_PlanOneGoalLearnedReach)->Unit(benchmark::kMicrosecond);

// `cogil bench`'s experiment_3b_all_cases_ms: the 128 scenes of Experiment 3B (a box and an
// obstacle each), planned one after another on one thread.
void BM_Experiment3BAllCases(benchmark::State& state) {
  const auto all = table4_library();
  const Command command = parse_command("push the box to the right");
  std::vector<Scene> scenes;
  const Json cases = read_json_file(data_path("experiments/3b.json")).at("cases");
  for (const Json& c : cases) {
    const JsonField f(c, "3b.json", c.at("id").get<std::string>());
    Scene s;
    s.objects.push_back({"box", f.at("box_position").vec3(), Vec3(18, 18, 12), "yellow"});
    s.obstacles.push_back({"obstacle", f.at("obstacle").at("position").vec3(),
                           f.at("obstacle").at("size").vec3(), "blue"});
    scenes.push_back(s);
  }
  if (scenes.size() != 128) {
    state.SkipWithError("3b.json does not hold 128 cases");
    return;
  }
  for (auto _ : state)
    for (const Scene& s : scenes)
      benchmark::DoNotOptimize(plan_task(all, {}, {}, test::isac(), s, "3b.json", command));
}
BENCHMARK(BM_Experiment3BAllCases)->Unit(benchmark::kMillisecond);

void BM_PlanTwoGoals(benchmark::State& state) {
  const auto all = behaviors();
  const Scene scene = two_objects();
  const Command command = parse_command("push the box to the right and push the ball to the left");
  Plan plan;
  for (auto _ : state) {
    plan = plan_task(all, {}, {}, test::isac(), scene, "scene.json", command);
    benchmark::DoNotOptimize(plan);
  }
  if (plan.decision != Decision::both) state.SkipWithError("the plan is not both");
}
BENCHMARK(BM_PlanTwoGoals)->Unit(benchmark::kMicrosecond);

void BM_RehearseArms(benchmark::State& state) {
  const Plan plan =
      plan_task(behaviors(), {}, {}, test::isac(), two_objects(), "scene.json",
                parse_command("push the box to the right and push the ball to the left"));
  if (plan.goals.size() != 2) {
    state.SkipWithError("the plan has no two goals");
    return;
  }
  const PlanOptions options;
  std::array<TimedJointPath, 2> paths;
  for (const GoalPlan& g : plan.goals)
    paths[g.arm == Arm::right ? 0 : 1] = {via_point_times(g.motion, options.settle_time),
                                          g.joint_path};
  for (auto _ : state) benchmark::DoNotOptimize(rehearse_arms(test::isac(), paths[0], paths[1]));
}
BENCHMARK(BM_RehearseArms)->Unit(benchmark::kMicrosecond);

// `cogil bench`'s irs_right_us and irs_left_us: one arm's motion for the push rehearsed, with
// range(0) 1 walks eq 76 beside the checks (RehearsalOptions::beside, on two threads), 0 in turn;
// range(1) 1 checks the idle arm, as the executive's one-arm attempts do (cogil bench does not).
void BM_RehearseOneArm(benchmark::State& state, Arm arm) {
  const Command command = parse_command("push the box to the right");
  const std::vector<Behavior> library = table4_library();
  const SequenceResult sequence = find_sequence(BehaviorGraph(library), command.goal);
  std::vector<Behavior> seq;
  for (const auto& name : sequence.sequence)
    for (const Behavior& b : library)
      if (b.name == name) seq.push_back(b);
  Scene scene;
  scene.objects.push_back({"box", Vec3(40, 0, -46), Vec3(18, 18, 12), "yellow"});
  Task task;
  task.target = scene.objects.front();
  task.direction = Direction::right;
  KinematicsWorkspace ws;
  forward_kinematics(test::isac(), arm, test::isac().arm(arm).home, ws);
  const std::vector<BehaviorMotion> motion = generate_motion(seq, task, ws.tool_position);
  RehearsalOptions options;
  options.beside =
      state.range(0) == 1 ? RehearsalOptions::Beside::always : RehearsalOptions::Beside::never;
  options.check_idle_arm = state.range(1) == 1;
  int beside = 0;
  for (auto _ : state) {
    const Rehearsal r = rehearse(test::isac(), arm, motion, scene, task.target, options);
    beside += r.beside;
    benchmark::DoNotOptimize(r);
  }
  state.counters["beside"] = static_cast<double>(beside) / static_cast<double>(state.iterations());
  state.counters["round_trip_ns"] = helper_round_trip_ns();
}
void BM_RehearseRightArm(benchmark::State& state) {
  BM_RehearseOneArm(state, Arm::right);
}
void BM_RehearseLeftArm(benchmark::State& state) {
  BM_RehearseOneArm(state, Arm::left);
}
BENCHMARK(BM_RehearseRightArm)
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->ArgNames({"beside", "idle"})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RehearseLeftArm)
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->ArgNames({"beside", "idle"})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace cogil

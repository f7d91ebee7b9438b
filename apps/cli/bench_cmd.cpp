#include <algorithm>
#include <chrono>

#include "apps/cli/common.h"
#include "core/beside.h"
#include "core/files.h"
#include "core/parallel.h"
#include "experiments/experiments.h"
#include "experiments/learning_experiments.h"
#include "language/command.h"
#include "perception/objects.h"
#include "teaching/teach.h"

namespace cogil::cli {
namespace {

template <typename F>
double median_us(F&& f, int repeats) {
  std::vector<double> times;
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    times.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  std::nth_element(times.begin(), times.begin() + repeats / 2, times.end());
  return times[repeats / 2];
}

}  // namespace

// Medians of the pipeline stages for a push of a box in front of the robot (the right arm's plan
// passes, so plan_us generates and rehearses one arm; bg/irs time each arm alone), against
// Table 24's BSG, BGRA, BGLA, IRSRA, IRSLA.
void add_bench_command(CLI::App& app) {
  auto json = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("bench", "Time the pipeline stages (medians, microseconds)");
  cmd->add_flag("--json", *json, "Print one JSON document");
  cmd->callback([json] {
    const RobotModel robot = read_robot_model(default_robot_urdf());
    const auto behaviors = experiment_behaviors();
    Scene scene;
    scene.objects.push_back({"box", Vec3(40, 0, -46), Vec3(18, 18, 12), "yellow"});
    const Command command = parse_command("push the box to the right");
    const int n = 51;
    SequenceResult sequence;
    const double bsg =
        median_us([&] { sequence = find_sequence(BehaviorGraph(behaviors), command.goal); }, n);
    std::vector<Behavior> seq;
    for (const auto& name : sequence.sequence)
      for (const auto& b : behaviors)
        if (b.name == name) seq.push_back(b);
    Task task;
    task.target = scene.objects.front();
    task.direction = Direction::right;
    std::vector<BehaviorMotion> motion[2];
    double bg[2], irs[2];
    for (Arm arm : kArms) {
      const int i = arm == Arm::right ? 0 : 1;
      KinematicsWorkspace ws;
      forward_kinematics(robot, arm, robot.arm(arm).home, ws);
      bg[i] = median_us([&] { motion[i] = generate_motion(seq, task, ws.tool_position); }, n);
      irs[i] = median_us([&] { rehearse(robot, arm, motion[i], scene, task.target); }, n);
    }
    const double plan =
        median_us([&] { plan_task(behaviors, {}, {}, robot, scene, "bench", command); }, n);
    // All 128 cases of Experiment 3B, both arms each where needed.
    const Json cases = read_json_file(data_path("experiments/3b.json")).at("cases");
    std::vector<Scene> scenes;
    for (const Json& c : cases) {
      Scene s;
      const JsonField f(c, "3b.json", c.at("id").get<std::string>());
      s.objects.push_back({"box", f.at("box_position").vec3(), Vec3(18, 18, 12), "yellow"});
      s.obstacles.push_back({"obstacle", f.at("obstacle").at("position").vec3(),
                             f.at("obstacle").at("size").vec3(), "blue"});
      scenes.push_back(s);
    }
    const double all_3b = median_us(
        [&] {
          for (const Scene& s : scenes) plan_task(behaviors, {}, {}, robot, s, "bench", command);
        },
        5);
    // The same 128 plans swept across the machine's cores (core/parallel.h), as the experiments
    // run them.
    const double all_3b_parallel = median_us(
        [&] {
          sweep(scenes.size(), [&](std::size_t i) {
            return plan_task(behaviors, {}, {}, robot, scenes[i], "bench", command).decision;
          });
        },
        5);
    // Issue 12's budgets: a plan with avoidance (the potential field, both arms) within 2 ms, and
    // with the global planner's way around a post within 100 ms.
    const Command avoiding = parse_command("push the box to the right while avoiding obstacles");
    const double field_us = median_us(
        [&] { plan_task(behaviors, {}, {}, robot, scenes.front(), "bench", avoiding); }, n);
    Scene post;
    post.objects.push_back({"box", Vec3(55, -25, -46), Vec3(18, 18, 12), "yellow"});
    post.obstacles.push_back({"post", Vec3(40, -20, -46), Vec3(4, 4, 40), "blue"});
    const double ompl_us =
        median_us([&] { plan_task(behaviors, {}, {}, robot, post, "bench", avoiding); }, 11);
    // Issue 4's budget: generalizing the 16 bundled reaching demonstrations (scores, features,
    // DMP, models) in under 5 ms.
    const std::vector<DemonstrationFile> reaching =
        set_files(bundled_set(read_demo_sets(data_path("demos")), "reaching"));
    const double teach = median_us([&] { learn_behavior("reaching", reaching, {}); }, 15);
    // Table 5's DMP (eqs 71-72): 100 steps of a 3-D rollout with 10 basis functions, learned from
    // the first reaching demonstration.
    DmpOptions dmp_options;
    dmp_options.basis_count = 10;
    const Dmp dmp = learn_dmp(trajectory_of(reaching.front().demonstration), dmp_options);
    RolloutSpec spec = demonstrated_spec(dmp);
    spec.dt = spec.tau / 100;
    // Toward a new start and goal each time, as a planner rolls a behavior out for every command
    // (rollout() sums the responses it keeps for the DMP), and for twelve DMPs in turn, more than
    // a thread keeps, so that each is rolled out as for the first time.
    int turn = 0;
    const double dmp_us = median_us(
        [&] {
          RolloutSpec moved = spec;
          moved.start += Vec3(turn % 4, turn % 3, -(turn % 5));
          moved.goal += Vec3(-(turn % 7), 2 * (turn % 2), turn % 3);
          turn = (turn + 1) % 16;
          rollout(dmp, moved);
        },
        201);
    std::vector<Dmp> dmps(12, dmp);
    for (std::size_t d = 0; d < dmps.size(); ++d)
      dmps[d].forcing.offsets(0, 0) += static_cast<double>(d);
    const double dmp_first_us = median_us(
        [&] { rollout(dmps[static_cast<std::size_t>(turn++) % dmps.size()], spec); }, 201);
    // The vision module on a 640 x 480 frame of this scene: ray-cast view, and eqs 11-18.
    const Camera camera = default_camera();
    RgbdFrame frame;
    const double render_us = median_us([&] { frame = render(scene, camera); }, 5);
    const double perceive_us = median_us([&] { perceive(frame, camera); }, 11);
    // Table 24's average row (data/experiments/table24.json, as printed), in ms.
    const Json table24 = read_json_file(data_path("experiments/table24.json")).at("table24");
    std::vector<double> printed;
    for (const Json& row : table24.at("rows"))
      if (row.at("label") == "Average") printed = row.at("values").get<std::vector<double>>();
    double dissertation_ms = 0;
    for (double v : printed) dissertation_ms += v;
    const auto ratio = [&](double ours_us, double theirs_ms) { return theirs_ms * 1000 / ours_us; };
    const Json report = {{"bsg_us", bsg},
                         {"bg_right_us", bg[0]},
                         {"bg_left_us", bg[1]},
                         {"irs_right_us", irs[0]},
                         {"irs_left_us", irs[1]},
                         {"plan_us", plan},
                         {"experiment_3b_all_cases_ms", all_3b / 1000},
                         {"experiment_3b_all_cases_parallel_ms", all_3b_parallel / 1000},
                         {"sweep_threads", sweep_threads()},
                         // Whether each arm's rehearsal walks eq 76 beside its checks (under
                         // 150 ns; core/beside.h), -1 on one thread.
                         {"helper_round_trip_ns", helper_round_trip_ns()},
                         {"plan_avoiding_field_us", field_us},
                         {"plan_avoiding_ompl_ms", ompl_us / 1000},
                         {"dissertation_total_ms", dissertation_ms},
                         {"teach_16_reaching_ms", teach / 1000},
                         {"render_640x480_ms", render_us / 1000},
                         {"perceive_640x480_ms", perceive_us / 1000},
                         {"dmp_rollout_us", dmp_us},
                         {"dmp_rollout_first_time_us", dmp_first_us},
                         {"speedup_vs_dissertation", ratio(plan, dissertation_ms)},
                         // How many times faster than Table 24's figure for the same stage; the
                         // 3B sweep against 128 of its plans.
                         {"ratio_to_dissertation",
                          {{"bsg", ratio(bsg, printed[0])},
                           {"bg_right", ratio(bg[0], printed[1])},
                           {"bg_left", ratio(bg[1], printed[2])},
                           {"irs_right", ratio(irs[0], printed[3])},
                           {"irs_left", ratio(irs[1], printed[4])},
                           {"plan", ratio(plan, dissertation_ms)},
                           {"experiment_3b_all_cases", ratio(all_3b, 128 * dissertation_ms)}}},
                         // dmpbbo's rollout of the same DMP, from issue 18's side-by-side
                         // measurement on this machine class (4.8 us was 16x its Euler loop and
                         // 78x its RK4): dmpbbo is not packaged in Debian, so not re-run here.
                         // dmpbbo integrates every time, so it is compared with the first time;
                         // its figures are from that machine, not this one.
                         {"ratio_to_peer",
                          {{"dmp_rollout_vs_dmpbbo_euler", 4.8 * 16 / dmp_first_us},
                           {"dmp_rollout_vs_dmpbbo_rk4", 4.8 * 78 / dmp_first_us}}}};
    if (*json) return print_json(report);
    for (auto& [k, v] : report.items()) std::cout << k << ": " << v << "\n";
  });
}

}  // namespace cogil::cli

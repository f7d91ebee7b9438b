#include <filesystem>
#include <fstream>

#include "apps/cli/common.h"
#include "apps/plan_report.h"
#include "apps/report.h"
#include "core/files.h"
#include "memory/library.h"

namespace cogil::cli {
namespace {

void say(const std::string& text) { std::cout << "\n== " << text << "\n"; }

void show_sequence(const BehaviorGraph& graph, const std::string& text) {
  const Command command = parse_command(text);
  std::cout << "command: \"" << text << "\"\n  parsed: " << to_json(command).dump() << "\n";
  const SequenceResult result = find_sequence(graph, command.goal);
  if (result.sequence.empty()) {
    std::cout << "  no sequence: " << result.reason << "\n";
    return;
  }
  std::cout << "  sequence (Dijkstra from starting, eq 65):";
  for (const auto& name : result.sequence) std::cout << " " << name;
  std::cout << "\n";
}

void show_plan(const BehaviorLibrary& library, const RobotModel& robot, const std::string& dir,
               const std::string& name, const Scene& scene, const std::string& text) {
  const std::string file = dir + "/" + name + ".json";
  std::ofstream(file) << to_json(scene).dump(2) << "\n";
  const Plan plan = plan_task(library, robot, scene, file, parse_command(text));
  const Vec3& p = scene.objects.front().position;
  std::cout << "scene " << file << ": box at {" << p.x() << ", " << p.y() << ", " << p.z() << "}";
  if (!scene.obstacles.empty()) std::cout << ", " << scene.obstacles.size() << " obstacle(s)";
  std::cout << "\n  command: \"" << text << "\"\n";
  for (const Attempt& a : plan.attempts) {
    std::cout << "  rehearsal, " << a.arm << " arm: " << to_string(a.rehearsal.verdict);
    if (!a.rehearsal.ok())
      std::cout << " (via point " << a.rehearsal.via_point << " of " << a.rehearsal.behavior
                << (a.rehearsal.link.empty() ? "" : ", " + a.rehearsal.link) << ")";
    std::cout << "\n";
  }
  std::cout << "  decision: " << to_string(plan.decision) << "\n  robot: \"" << plan.message
            << "\"\n";
}

Scene box_scene(double x, double y) {
  Scene scene;
  scene.objects.push_back({"box", Vec3(x, y, -46), Vec3(18, 18, 12), "yellow"});
  return scene;
}

}  // namespace

void add_demo_command(CLI::App& app) {
  auto dir = std::make_shared<std::string>("out/demo");
  CLI::App* cmd = app.add_subcommand("demo", "The guided demonstration of the whole system");
  cmd->add_option("--dir", *dir, "Where the demo writes its library and files")
      ->capture_default_str();
  cmd->callback([dir] {
    namespace fs = std::filesystem;
    fs::create_directories(*dir);
    const std::string path = (fs::path(*dir) / "library.db").string();
    fs::remove(path);

    say("1. A fresh behavior library (SQLite, " + path + ") holds only the built-in behaviors");
    BehaviorLibrary library(path);
    std::cout << behavior_table(library.behaviors());

    say("2. The teacher enters the basic behaviors of Table 4 (pre / internal / post of Table 1)");
    library.store_all(table4_behaviors());
    std::cout << behavior_table(library.behaviors());
    std::cout << "(yo-yo motion's internal constraint is 1, keep similar dynamics, as the text and\n"
                 " Experiment 2 say; Table 4 prints 2.)\n";

    say("3. The behavior graph (Fig. 43): an edge wherever a post-result meets a pre-condition");
    const BehaviorGraph graph(library.behaviors());
    for (const Behavior& from : graph.nodes()) {
      std::cout << "  " << from.name << " ->";
      for (std::size_t to : graph.successors(*graph.index_of(from.name)))
        std::cout << " " << graph.nodes()[to].name << ";";
      std::cout << "\n";
    }
    const std::string dot = (fs::path(*dir) / "graph.dot").string();
    std::ofstream(dot) << graph_dot(graph);
    std::cout << "(" << graph.edges().size() << " edges; Graphviz file " << dot << ")\n";

    say("4. Commands are parsed (eqs 52-64) and sequenced");
    show_sequence(graph, "Push the box to the right");
    show_sequence(graph, "Could you push the box to the left while avoiding obstacles");
    show_sequence(graph, "Play the yo-yo");

    say("5. A behavior the library lacks must be taught");
    library.remove("grasping");
    show_sequence(BehaviorGraph(library.behaviors()), "Play the yo-yo");
    show_sequence(BehaviorGraph(library.behaviors()), "shake the toy");
    say("6. Rehearsal decides which arm (Experiment 3A): right first, then left, else refuse");
    library.store(table4_behaviors()[8]);  // grasping back
    const RobotModel robot = read_robot_model(default_robot_urdf());
    std::cout << "robot: " << robot.source() << " (6 DOF per arm)\n";
    show_plan(library, robot, *dir, "location1", box_scene(40, -40), "Push the box to the right");
    show_plan(library, robot, *dir, "location3", box_scene(40, 25), "Push the box to the right");
    show_plan(library, robot, *dir, "location10", box_scene(70, 90), "Push the box to the right");
    Scene blocked = box_scene(40, -40);
    blocked.obstacles.push_back({"obstacle", Vec3(40, -15, -46), Vec3(20, 20, 20), "blue"});
    show_plan(library, robot, *dir, "obstacle", blocked, "Push the box to the right");

    std::cout << "\nDone. Try: build/cogil sequence --library " << path
              << " --command \"push the box forward\" --json\n";
  });
}

}  // namespace cogil::cli

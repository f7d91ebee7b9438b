#include "demo/guided_demo.h"

#include <filesystem>
#include <fstream>

#include <iostream>
#include "core/files.h"
#include "execution/executor.h"
#include "experiments/experiments.h"
#include "experiments/learning_experiments.h"
#include "memory/behavior_report.h"
#include "perception/objects.h"
#include "planning/graph_report.h"
#include "speech/listen.h"
#include "speech/speaker.h"
#include "teaching/dialogue_lines.h"

namespace cogil {
namespace {

namespace fs = std::filesystem;

void say(const std::string& text) {
  std::cout << "\n== " << text << "\n";
}

Scene box_scene(double x, double y) {
  Scene scene;
  scene.objects.push_back({"box", Vec3(x, y, -46), Vec3(18, 18, 12), "yellow"});
  return scene;
}

class Demo {
 public:
  explicit Demo(const std::string& dir)
      : dir_(dir),
        library_path_((fs::path(dir) / "library.db").string()),
        robot_(read_robot_model(default_robot_urdf())),
        sets_(read_demo_sets(data_path("demos"))) {
    fs::create_directories(dir_);
    fs::remove(library_path_);
  }

  void run() {
    say("1. A fresh behavior library (SQLite, " + library_path_ + "): only the built-in behaviors");
    std::cout << behavior_table(BehaviorLibrary(library_path_).behaviors());

    say("2. The robot is told to push the box; it knows no behavior for that");
    plan("location1", box_scene(40, -40), "Push the box to the right");

    say("3. Appendix E's dialogue: the teacher shows reaching (Experiment 1A, 16 demonstrations)");
    teach_by_dialogue("reaching the object", "reaching");

    say("4. Pushing left and right, taught from 8 demonstrations each (Figs 55-56)");
    teach_set("pushing right", "pushing_right");
    teach_set("pushing left", "pushing_left");
    graph_edges();

    say("5. Now it plans: sequence (Dijkstra), motion (Table 5), rehearsal per arm, decision");
    const Scene location1 = look(box_scene(40, -40));
    const Plan chosen = plan("location1", location1, "Push the box to the right");
    plan("location3", box_scene(40, 25), "Push the box to the right");
    plan("location10", box_scene(70, 90), "Push the box to the right");
    Scene blocked = box_scene(40, -40);
    blocked.obstacles.push_back({"obstacle", Vec3(40, -15, -46), Vec3(20, 20, 20), "blue"});
    plan("obstacle", blocked, "Push the box to the right");
    plan("obstacle", blocked, "Push the box to the right while avoiding obstacles");

    say("6. The chosen plan runs on the body (MuJoCo physics, joint PID control)");
    execute(location1, chosen);

    say("6b. Two goals joined by \"and\": one arm each, rehearsed against each other, run at once");
    Scene two = box_scene(45, -30);
    two.objects.push_back({"ball", Vec3(45, 30, -46), Vec3(10, 10, 10), "red"});
    execute(two, plan("two_goals", two, "Push the box to the right and push the ball to the left"),
            "execution_both.json");

    say("7. Experiment 2: the yo-yo. Grasping is added by hand; yo-yo motion is segmented out of");
    std::cout << "   demonstrated sequences (reaching, grasping, yo-yo motion) at five locations\n";
    learn_yoyo();

    say("8. By voice: espeak-ng speaks the command, PocketSphinx hears it, the robot answers "
        "aloud");
    voice("could you push the box to the left", box_scene(40, 25));

    std::cout << "\nDone. Try: build/cogil plan --library " << library_path_ << " --scene " << dir_
              << "/location3.json --command \"push the box to the left\"\n";
  }

 private:
  // The camera's view of the table (rendered RGB-D), and the scene the vision module finds in it.
  Scene look(const Scene& table) {
    const Camera camera = default_camera();
    const RgbdFrame frame = render(table, camera);
    write_frame(frame, dir_ + "/rgb.png", dir_ + "/depth.png");
    std::ofstream(dir_ + "/camera.json") << to_json(camera).dump(2) << "\n";
    const std::vector<SeenObject> seen = perceive(frame, camera);
    std::cout << "  the camera sees (" << dir_ << "/rgb.png, depth.png):";
    for (const SeenObject& o : seen)
      std::cout << " " << o.color << " at {" << o.position.x() << ", " << o.position.y() << ", "
                << o.position.z() << "} size {" << o.size.x() << ", " << o.size.y() << ", "
                << o.size.z() << "};";
    std::cout << "\n";
    return to_scene(seen, table.table_z);
  }

  Plan plan(const std::string& name, const Scene& scene, const std::string& text) {
    const std::string file = dir_ + "/" + name + ".json";
    std::ofstream(file) << to_json(scene).dump(2) << "\n";
    const Plan p =
        plan_task(BehaviorLibrary(library_path_), robot_, scene, file, parse_command(text));
    const Vec3& at = scene.objects.front().position;
    std::cout << "scene " << file << ": " << scene.objects.front().name << " at {" << at.x() << ", "
              << at.y() << ", " << at.z() << "}" << (scene.obstacles.empty() ? "" : ", an obstacle")
              << "\n  command: \"" << text << "\"\n";
    if (!p.sequence.sequence.empty()) {
      std::cout << "  sequence:";
      for (const auto& b : p.sequence.sequence) std::cout << " " << b << ";";
      std::cout << "\n";
    }
    for (const Attempt& a : p.attempts) {
      if (a.arm == Strategy::both && !p.command.also.empty()) {
        std::cout << "  rehearsal, both arms together: " << to_string(a.rehearsal.verdict)
                  << " (closest " << a.arm_clearance << " cm apart)\n";
        continue;
      }
      std::cout << "  rehearsal, " << to_string(a.arm) << " arm";
      if (!p.command.also.empty())
        std::cout << " (" << (a.goal == 0 ? p.command.object : p.command.also[0].object) << ")";
      std::cout << ": " << to_string(a.rehearsal.verdict);
      if (!a.rehearsal.ok())
        std::cout << " (via point " << a.rehearsal.via_point << " of " << a.rehearsal.behavior
                  << (a.rehearsal.link.empty() ? "" : ", " + a.rehearsal.link) << ")";
      std::cout << "\n";
    }
    std::cout << "  decision: " << to_string(p.decision) << "\n  robot: \"" << p.message << "\"\n";
    return p;
  }

  void teach_by_dialogue(const std::string& spoken_name, const std::string& set) {
    BehaviorLibrary library(library_path_);
    Dialogue dialogue(library);
    const auto files = set_files(bundled_set(sets_, set));
    auto turn = [&](const std::string& human, bool show) {
      const std::string robot = dialogue_turn(dialogue, human);
      if (show) std::cout << "  teacher: " << human << "\n  robot:   " << robot << "\n";
    };
    turn("I will show you how to use the " + spoken_name + " behavior", true);
    for (std::size_t i = 0; i < files.size(); ++i) {
      const bool show = i < 2 || i + 1 == files.size();
      if (i == 2) std::cout << "  ... (demonstrations 3 to " << files.size() - 1 << ")\n";
      turn(cue_sentence({CueKind::demonstration, int(i) + 1}), show);
      turn("I am ready", show);
      turn(data_path(files[i].path.substr(std::string("data/").size())), show);
      turn("Stop recording", show);
    }
    turn("That's the end of the demonstrations", true);
  }

  void teach_set(const std::string& name, const std::string& set) {
    BehaviorLibrary library(library_path_);
    const Lesson lesson = teach(library, name, set_files(bundled_set(sets_, set)));
    std::cout << "  '" << name << "' from " << lesson.files << " demonstrations: features "
              << lesson.features << " (pre " << describe(lesson.behavior.pre) << ", post "
              << describe(lesson.behavior.post) << ")\n";
  }

  void graph_edges() {
    const BehaviorGraph graph(BehaviorLibrary(library_path_).behaviors());
    std::cout << "  the behavior graph, built by pre/post matching (no edge taught by hand):\n";
    for (const GraphNode& from : graph.nodes()) {
      std::cout << "    " << from.name << " ->";
      for (std::size_t to : graph.successors(*graph.index_of(from.name)))
        std::cout << " " << graph.nodes()[to].name << ";";
      std::cout << "\n";
    }
    std::ofstream(dir_ + "/graph.dot") << graph_dot(graph);
  }

  void execute(const Scene& scene, const Plan& plan, const std::string& file = "execution.json") {
    if (plan.decision == Decision::learn || plan.decision == Decision::refuse) return;
    const ExecutionResult r = execute_plan(robot_, scene, scene.objects.front(), plan);
    const Vec3& d = r.target_displacement;
    const std::string& object = scene.objects.front().name;
    std::cout << "  " << to_string(r.arm) << " arm, " << r.sim_time << " s simulated in "
              << r.wall_time << " s\n  the " << object << " moved {" << d.x() << ", " << d.y()
              << ", " << d.z() << "} cm (right is -y, up is +z); reach error " << r.reach_error
              << " cm; obstacle contact " << (r.obstacle_contact ? "yes" : "no") << "; touched the "
              << object << " early " << (r.early_target_contact ? "yes" : "no")
              << (r.grasped ? "; grasped it" : "")
              << "\n  outcome: " << (r.success ? "success" : "failure") << " (" << dir_ << "/"
              << file << ")\n";
    for (const ExecutionResult& g : r.goals)
      std::cout << "    " << g.target << ", " << to_string(g.arm) << " arm: moved "
                << g.displacement_along << " cm along its push, "
                << (g.success ? "success" : "failure") << "\n";
    std::ofstream(dir_ + "/" + file) << to_json(r, true).dump(1) << "\n";
  }

  void learn_yoyo() {
    Scene toy;
    toy.objects.push_back({"yo-yo", Vec3(45, -30, -46), Vec3(6, 6, 6), "red"});
    plan("yoyo", toy, "Play the yo-yo");
    BehaviorLibrary(library_path_).store(manual_behavior("grasping", 1, 0, 3));
    std::cout << "  (the teacher adds grasping {1, 0, 3} by hand)\n";
    BehaviorLibrary library(library_path_);
    const Lesson lesson =
        teach(library, "yo-yo motion", set_files(bundled_set(sets_, "yoyo_playing")));
    std::cout << "  segments of the demonstrations:";
    for (const SegmentSummary& s : lesson.segments)
      std::cout << " " << (s.matches.empty() ? "NEW" : s.matches.front()) << " " << s.features
                << ";";
    std::cout << "\n  learned 'yo-yo motion' " << lesson.features << " (internal "
              << describe(lesson.behavior.internal) << "), DMP within " << lesson.dmp_rms
              << " cm of the examples\n";
    const SequenceResult r =
        find_sequence(BehaviorGraph(library.behaviors()), parse_command("Play the yo-yo").goal);
    std::cout << "  \"Play the yo-yo\" -> sequence:";
    for (const auto& b : r.sequence) std::cout << " " << b << ";";
    std::cout << "\n";
    execute(toy, plan("yoyo", toy, "Play the yo-yo"), "execution_yoyo.json");
  }

  void voice(const std::string& text, const Scene& scene) {
    const std::string heard_wav = dir_ + "/command.wav", answer_wav = dir_ + "/answer.wav";
    speak(text, heard_wav, {"en-us", 150, 50});
    const ListenResult heard = listen(heard_wav);
    std::cout << "  spoken: \"" << text << "\" -> " << heard_wav << "\n  heard:  \"" << heard.text
              << "\" (" << (heard.understood() ? "understood" : heard.reason) << ", decoded in "
              << heard.decoding.decode_ms << " ms)\n";
    if (!heard.command) return;
    const Plan p = plan("voice", scene, heard.text);
    speak(p.message, answer_wav);
    std::cout << "  the answer is spoken in " << answer_wav << "\n";
  }

  std::string dir_, library_path_;
  RobotModel robot_;
  std::vector<DemoSet> sets_;
};

}  // namespace

void run_guided_demo(const std::string& dir) {
  Demo(dir).run();
}

}  // namespace cogil

// Experiment 2: the yo-yo (Figs 69-73, Tables 17-18).
#include <algorithm>
#include <cstdio>

#include "core/files.h"
#include "execution/executor.h"
#include "experiments/common.h"
#include "experiments/figure_data.h"
#include "experiments/learning_experiments.h"
#include "experiments/printed.h"
#include "language/command.h"
#include "learning/cycles.h"
#include "learning/dtw.h"
#include "primitives/dmp.h"

namespace cogil {

using namespace experiment;

namespace {

double path_length(const Eigen::Matrix3Xd& p) {
  double sum = 0;
  for (Eigen::Index i = 1; i < p.cols(); ++i) sum += (p.col(i) - p.col(i - 1)).norm();
  return sum;
}

Eigen::Matrix3Xd points_of(const Trajectory& t, std::size_t count) {
  const Trajectory u = resample_uniform(t, count);
  Eigen::Matrix3Xd p(3, static_cast<Eigen::Index>(count));
  for (std::size_t i = 0; i < count; ++i) p.col(static_cast<Eigen::Index>(i)) = u.points[i];
  return p;
}

struct Similarity {
  double dtw = 0, length = 0;
  double ratio() const { return dtw / length; }
};

// The lesson's DMP from an example's start to its end (Fig 73), against the example.
struct DmpRun {
  Trajectory demonstrated, generated;
  Similarity similarity;
};

// The similarity is the DTW distance (the RMS distance of matched samples) over the generated
// path's length.
std::vector<DmpRun> against_dmp(const Lesson& lesson) {
  if (!lesson.behavior.models.dmp)
    throw std::logic_error("Experiment 2: '" + lesson.behavior.name +
                           "' was learned without a DMP");
  const Dmp& dmp = *lesson.behavior.models.dmp;
  std::vector<DmpRun> out;
  for (const Demonstration& e : lesson.examples) {
    DmpRun r{trajectory_of(e), {}, {}};
    const Trajectory& demo = r.demonstrated;
    r.generated =
        rollout(dmp, {demo.points.front(), demo.points.back(), demo.duration(), 0.01, 0, 0});
    const Eigen::Matrix3Xd g = points_of(r.generated, generalization::kShapeSamples);
    r.similarity = {dtw(g, points_of(demo, generalization::kShapeSamples)), path_length(g)};
    out.push_back(std::move(r));
  }
  return out;
}

// Fig 73: each yo-yo motion demonstrated and generated (a row per sample), and the DMP's start
// and goal (the demonstration's first and last points).
std::vector<Table> fig73_data(const std::vector<DmpRun>& runs) {
  Table paths("2_yoyo_paths", "", path_columns({"yo-yo motion", "trajectory"}));
  Table goals(
      "2_yoyo_goals", "",
      {"yo-yo motion", "start x", "start y", "start z", "goal x", "goal y", "goal z", "duration"});
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const DmpRun& r = runs[i];
    add_path(paths, {i + 1, "demonstrated"}, r.demonstrated);
    add_path(paths, {i + 1, "generated"}, r.generated);
    const Vec3 &start = r.demonstrated.points.front(), &goal = r.demonstrated.points.back();
    goals.add({i + 1, start.x(), start.y(), start.z(), goal.x(), goal.y(), goal.z(),
               r.demonstrated.duration()});
  }
  return {std::move(paths), std::move(goals)};
}

// Fig 73's sequences: the planned motion at a location, behavior after behavior on one clock.
void add_sequence(Table& t, std::size_t location, const Box& yoyo, const Plan& plan) {
  const Vec3& at = yoyo.position;
  double t0 = 0;
  for (const BehaviorMotion& m : plan.motion) {
    if (m.trajectory.empty()) continue;
    add_path(t, {location, at.x(), at.y(), at.z(), m.behavior, to_string(m.method)}, m.trajectory,
             t0 - m.trajectory.times.front());
    t0 += m.trajectory.duration();
  }
}

std::string percent(double ratio) {
  char text[32];
  std::snprintf(text, sizeof text, "%g %%", 100 * ratio);
  return text;
}

Table similarity_table(ExperimentReport& r, const std::string& part, const std::string& label,
                       const std::vector<Similarity>& rows, const std::string& title,
                       const char* unit, const std::vector<double>& printed_ratios) {
  const double criterion = printed().table17_criterion;
  Table t(r.id + "_" + part, title,
          {"name", "DTW distance", "path length", "unit", "ratio (%)", "< " + percent(criterion),
           "dissertation (%)"});
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Similarity& s = rows[i];
    const bool pass = s.ratio() < criterion;
    const std::string name = label + " " + std::to_string(i + 1);
    r.rows.push_back({{"part", part},
                      {"name", name},
                      {"dtw", s.dtw},
                      {"path_length", s.length},
                      {"unit", unit},
                      {"ratio", s.ratio()},
                      {"similar", pass}});
    t.add({name, Cell(s.dtw, 3), Cell(s.length, 2), unit, Cell(100 * s.ratio(), 2), pass,
           i < printed_ratios.size() ? Cell(100 * printed_ratios[i], 2) : Cell()});
  }
  return t;
}

}  // namespace

ExperimentReport experiment_2(const RobotModel& robot) {
  const std::vector<DemoSet> sets = read_demo_sets(data_path("demos"));
  const PrintedNumbers& p = printed();
  ExperimentReport r{"2", "Experiment 2: yo-yo playing (Figs 69-73, Tables 17-18)"};
  std::vector<Behavior> library = with_terminals(
      {learn_behavior("reaching", set_files(bundled_set(sets, "reaching")), {}).behavior,
       manual_behavior("grasping", 1, 0, 3)});  // added by the teacher, as in the dissertation
  const Lesson yoyo =
      learn_behavior("yo-yo motion", set_files(bundled_set(sets, "yoyo_playing")), library);
  library.push_back(yoyo.behavior);
  Table segments("2", "Segmentation", {"segment", "features", "recognised as"});
  int recognised = 0;
  for (std::size_t i = 0; i < yoyo.segments.size(); ++i) {
    const SegmentSummary& s = yoyo.segments[i];
    recognised += !s.matches.empty();
    r.rows.push_back({{"part", "segmentation"},
                      {"segment", i + 1},
                      {"features", features_json(s.features)},
                      {"matches", s.matches}});
    segments.add({i + 1, to_string(s.features),
                  s.matches.empty() ? "new: yo-yo motion" : joined(s.matches)});
  }
  // Generation (Figs 72-73): the graph's sequence, planned at three of the yo-yo's locations.
  const Command play = parse_command("play the yo-yo");
  Table generation("2_generation", "Generation",
                   {"yo-yo at", "sequence", "methods", "decision", "on the body"});
  Table sequences(
      "2_sequence_paths", "",
      path_columns({"location", "yo-yo x", "yo-yo y", "yo-yo z", "behavior", "method"}));
  std::size_t location = 0;
  for (const Vec3& at : {Vec3(35, -30, -46), Vec3(42, -22, -46), Vec3(48, -35, -46)}) {
    const Box box{"yo-yo", at, Vec3(6, 4, 6), "yellow"};
    const Plan plan = plan_task(library, {}, {}, robot, scene_with(box), "experiment 2", play);
    add_sequence(sequences, ++location, box, plan);
    std::vector<std::string> methods;
    for (const BehaviorMotion& m : plan.motion) methods.push_back(to_string(m.method));
    Json row = {{"part", "generation"},
                {"position", to_json(at)},
                {"sequence", plan.sequence.sequence},
                {"decision", decision_of(plan)},
                {"attempts", attempts_json(plan)}};
    std::string body = "not executed";
    // Executed in MuJoCo (only an approved motion: the execution guard): the gripper takes the
    // toy, the toy follows.
    if (!plan.motion.empty() && plan.decision != Decision::refuse) {
      ExecutionOptions o;
      o.record_dt = 0;
      const ExecutionResult e = execute_plan(robot, scene_with(box), box, plan, o);
      row["execution"] = to_json(e, false);
      char moved[96];
      std::snprintf(moved, sizeof moved, "%s, %s, toy rose %.1f cm",
                    e.success ? "success" : "failed", e.grasped ? "grasped" : "not grasped",
                    e.target_displacement.z());
      body = moved;
    }
    r.rows.push_back(std::move(row));
    generation.add(
        {vec(at, 0), joined(plan.sequence.sequence), joined(methods), decision_of(plan), body});
  }
  // Table 17: the learned DMP from each demonstration's start to its end, against it.
  const std::vector<DmpRun> runs = against_dmp(yoyo);
  std::vector<Similarity> generated;
  for (const DmpRun& g : runs) generated.push_back(g.similarity);
  Table table17 = similarity_table(r, "table17", "generated trajectory", generated, "Table 17",
                                   "cm", p.table17_ratios);
  // Table 18: the cyclic demonstration's five yo-yo motions normalized as Fig 96 (start-
  // subtracted, divided by their amplitude) against their mean, the generalized motion.
  const Demonstration& cyclic = bundled_set(sets, "yoyo_cyclic").demonstrations.at(0);
  const std::vector<Cycle> cycles = split_cycles(cyclic).value();
  const Eigen::Matrix3Xd mean = mean_cycle(cycles);
  std::vector<Similarity> cyclic_rows;
  for (const Cycle& c : cycles) cyclic_rows.push_back({dtw(c.normalized, mean), path_length(mean)});
  const Lesson cyclic_lesson =
      learn_behavior("yo-yo motion", {{"data/demos/yoyo_cyclic/01.json", cyclic}}, {});
  Table table18 = similarity_table(r, "table18", "yo-yo motion", cyclic_rows, "Table 18",
                                   "amplitudes", p.table18_ratios);

  double worst = 0;
  int similar = 0, at_goal = 0;
  for (const Similarity& s : generated) {
    worst = std::max(worst, s.ratio());
    similar += s.ratio() < p.table17_criterion;
    at_goal += s.ratio() < p.table17_goal;
  }
  int cyclic_similar = 0;
  for (const Similarity& s : cyclic_rows) cyclic_similar += s.ratio() < p.table17_criterion;
  const int known_segments = static_cast<int>(yoyo.segments.size()) - 1;
  r.summary = {{"recognised", recognised},
               {"known_segments", known_segments},
               {"yoyo_features", features_json(yoyo.features)},
               {"cyclic_features", features_json(cyclic_lesson.features)},
               {"cycles", cyclic_lesson.examples.size()},
               {"worst_ratio", worst},
               {"similar", similar},
               {"within_goal", at_goal},
               {"generated", generated.size()},
               {"dmp_rms_cm", yoyo.dmp_rms},
               {"cyclic_similar", cyclic_similar}};
  r.summary["sequence"] = find_sequence(BehaviorGraph(library), play.goal).sequence;
  const std::string criterion = percent(p.table17_criterion);
  table18.notes = {
      "Searching the library recognised " + std::to_string(recognised) + " of " +
      std::to_string(known_segments) + " known segments; yo-yo motion learned as " +
      to_string(yoyo.features) + " (cyclic demonstration: " + to_string(cyclic_lesson.features) +
      " from " + std::to_string(cyclic_lesson.examples.size()) + " cycles); " +
      std::to_string(similar) + " of " + std::to_string(generated.size()) +
      " generated yo-yo motions within " + criterion + " (worst " + num(100 * worst, 2) + " %), " +
      std::to_string(at_goal) + " within " + percent(p.table17_goal) + "; " +
      std::to_string(cyclic_similar) + " of " + std::to_string(cyclic_rows.size()) +
      " cyclic yo-yo motions within " + criterion + " of their mean."};
  r.tables = {std::move(segments), std::move(generation), std::move(table17), std::move(table18)};
  r.figure_data = fig73_data(runs);
  r.figure_data.push_back(std::move(sequences));
  return r;
}

}  // namespace cogil

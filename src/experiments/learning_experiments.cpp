#include "experiments/learning_experiments.h"

#include "experiments/body_experiments.h"
#include "experiments/experiment_format.h"
#include "experiments/experiment_1c.h"

#include <cstdio>
#include <random>

#include "core/error.h"
#include "core/files.h"
#include "learning/cycles.h"
#include "learning/dtw.h"
#include "primitives/dmp.h"

namespace cogil {

using namespace experiment_format;

namespace {

const Vec3 kPushLocations[] = {{45, -20, -46}, {40, 0, -46}, {50, 12, -46}, {38, -35, -46}};
const Vec3 kBoxSize(18, 18, 12);

}  // namespace

const DemoSet& bundled_set(const std::vector<DemoSet>& sets, const std::string& name) {
  for (const DemoSet& s : sets)
    if (s.name == name) return s;
  throw_input_error(data_path("demos/index.json"), "sets", "'" + name + "'", "is missing");
}

std::vector<DemonstrationFile> set_files(const DemoSet& set) {
  std::vector<DemonstrationFile> files;
  for (std::size_t i = 0; i < set.demonstrations.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "/%02zu.json", i + 1);
    files.push_back({"data/demos/" + set.name + name, set.demonstrations[i]});
  }
  return files;
}

ExperimentTable experiment_1a(const RobotModel& robot) {
  const std::vector<DemoSet> sets = read_demo_sets(data_path("demos"));
  struct Printed {
    const char* set;
    const char* arm;  // "" = both
    const char* label;
    const char* table;
    std::array<double, 4> pre;
    std::array<double, 3> internal;
    std::array<double, 4> post;
  };
  const Printed printed[] = {
      {"reaching",
       "left",
       "reaching, left arm",
       "25",
       {0.0442, 0.0717, 0, 0},
       {0.1250, 0.0748, 0},
       {0.9559, 0.0406, 0, 0}},
      {"reaching",
       "right",
       "reaching, right arm",
       "25",
       {0.0475, 0.0807, 0, 0},
       {0.1250, 0.0520, 0},
       {0.9476, 0.0360, 0, 0}},
      {"reaching_coaching",
       "",
       "reaching, coaching",
       "25",
       {0.2477, 0.0337, 0, 0},
       {0.2498, 0.0058, 0},
       {0.9989, 0, 0, 0}},
      {"pushing_left",
       "",
       "pushing left",
       "26",
       {0.8514, 0, 0, 0},
       {0.1111, 0.0238, 0},
       {0.8965, 0, 0, 0}},
      {"pushing_right",
       "",
       "pushing right",
       "26",
       {0.7450, 0, 0, 0},
       {0.1111, 0.1897, 0},
       {0.9909, 0, 0, 0}},
      {"pushing_left_coaching",
       "",
       "pushing left, coaching",
       "26",
       {0.9475, 0, 0, 0},
       {0.2496, 0.1372, 0},
       {0.9984, 0, 0, 0}},
      {"pushing_right_coaching",
       "",
       "pushing right, coaching",
       "26",
       {0.9444, 0, 0, 0},
       {0.2498, 0.1158, 0},
       {0.9989, 0, 0, 0}},
  };
  ExperimentTable t;
  t.id = "1a";
  t.markdown =
      "# Experiment 1A: generalization (Figs 53-56, Tables 25-27) and pushing at four locations\n\n"
      "| set | n | pre F1-F4 | internal F1-F3 | post F1-F4 | features | Table 27 | dissertation "
      "pre / internal / post |\n"
      "|---|---|---|---|---|---|---|---|\n";
  t.csv =
      "part,name,n,pre1,pre2,pre3,pre4,int1,int2,int3,post1,post2,post3,post4,features,expected,"
      "decision,attempts\n";
  int agree = 0;
  for (const Printed& p : printed) {
    const DemoSet& set = bundled_set(sets, p.set);
    std::vector<Demonstration> demos;
    for (const Demonstration& d : set.demonstrations)
      if (!*p.arm || to_string(d.arm) == std::string(p.arm)) demos.push_back(d);
    const FeatureScores s = score(demos);
    const Features f = generalize(s);
    agree += f == set.expected;
    t.rows.push_back(
        {{"part", "generalization"},
         {"set", p.label},
         {"demonstrations", demos.size()},
         {"scores", scores_json(s)},
         {"features", features_json(f)},
         {"table27", features_json(set.expected)},
         {"agrees", f == set.expected},
         {"dissertation",
          {{"table", p.table}, {"pre", p.pre}, {"internal", p.internal}, {"post", p.post}}}});
    t.markdown += "| " + std::string(p.label) + " | " + std::to_string(demos.size()) + " | " +
                  list(s.pre) + " | " + list(s.internal) + " | " + list(s.post) + " | " + str(f) +
                  " | " + str(set.expected) + " | " + list(p.pre) + " / " + list(p.internal, 2) +
                  " / " + list(p.post) + " |\n";
    t.csv += "generalization,\"" + std::string(p.label) + "\"," + std::to_string(demos.size()) +
             "," + list(s.pre, 4, ",") + "," + list(s.internal, 3, ",") + "," +
             list(s.post, 4, ",") + ",\"" + str(f) + "\",\"" + str(set.expected) + "\",,\n";
  }
  // Generation: the behaviors just learned, the box at the four locations of the pushing sets.
  const std::vector<Behavior> behaviors = with_terminals(
      {learn_behavior("reaching", set_files(bundled_set(sets, "reaching")), {}).behavior,
       learn_behavior("pushing left", set_files(bundled_set(sets, "pushing_left")), {}).behavior,
       learn_behavior("pushing right", set_files(bundled_set(sets, "pushing_right")), {})
           .behavior});
  t.markdown +=
      "\n| location | box | command | sequence | decision | attempts | box moves "
      "|\n|---|---|---|---|---|---|---|\n";
  int feasible = 0, n = 0;
  std::vector<PushEvaluation> executed;
  for (const char* dir : {"left", "right"}) {
    // As far as the teachers pushed the box (about 20 cm), not the 7 cm default; the approach stops
    // 10 cm from the face, not 6, because the executed pushes run on 1C's body, whose hand misses
    // by 3-4 cm (at 6 cm the right hand touched the box early in three of the four right pushes).
    double travel = 0;
    const DemoSet& pushes = bundled_set(sets, std::string("pushing_") + dir);
    for (const Demonstration& d : pushes.demonstrations)
      travel += (d.target.end - d.target.start).norm() / pushes.demonstrations.size();
    PlanOptions options;
    options.task_defaults.push_distance = travel - robot.arm(Arm::right).hand_radius;
    options.task_defaults.clearance = 10.0;
    for (std::size_t i = 0; i < 4; ++i) {
      const Box box{"box", kPushLocations[i], kBoxSize, "yellow"};
      const std::string command = std::string("push the box to the ") + dir;
      const Plan plan = plan_task(behaviors, {}, {}, robot, scene_with(box), "experiment 1a",
                                  parse_command(command), options);
      const bool ok = plan.decision == Decision::right || plan.decision == Decision::left;
      Vec3 moved = Vec3::Zero();
      if (ok) moved = plan.attempts.back().rehearsal.target_displacement;
      feasible += ok;
      ++n;
      std::string seq;
      for (const auto& b : plan.sequence.sequence) seq += (seq.empty() ? "" : ", ") + b;
      // Table 15: the push executed on 1C's miscalibrated body (1A used no compensator), its
      // path compared with the pushes demonstrated at this location.
      if (ok) {
        std::vector<Demonstration> here;
        for (const Demonstration& d : pushes.demonstrations)
          if ((d.target.start - box.position).norm() < 1e-6) here.push_back(d);
        executed.push_back(
            evaluate_push(std::string("1-") + (dir[0] == 'l' ? "L" : "R") + std::to_string(i + 1),
                          robot, scene_with(box), box, plan, here, with_isac_body_error()));
      }
      t.rows.push_back({{"part", "generation"},
                        {"location", i + 1},
                        {"position", to_json(box.position)},
                        {"command", command},
                        {"sequence", plan.sequence.sequence},
                        {"decision", to_string(plan.decision)},
                        {"attempts", attempts_json(plan)},
                        {"target_displacement", to_json(moved)},
                        {"executed", ok ? table15_json({executed.back()})["pushes"][0] : Json()},
                        {"message", plan.message}});
      t.markdown += "| " + std::to_string(i + 1) + " | " + vec(box.position, 0) + " | " + command +
                    " | " + seq + " | " + to_string(plan.decision) + " | " + verdicts(plan) +
                    " | " + vec(moved, 1) + " |\n";
      t.csv += "generation,\"" + command + " @" + std::to_string(i + 1) + "\",,,,,,,,,,,,,\"" +
               seq + "\",," + to_string(plan.decision) + ",\"" + verdicts(plan) + "\"\n";
    }
  }
  t.summary = {{"sets", std::size(printed)},
               {"features_agree_with_table27", agree},
               {"pushes", n},
               {"pushes_planned", feasible},
               {"table15", table15_json(executed)}};
  t.markdown += "\nStored features agree with Table 27 for " + std::to_string(agree) + " of " +
                std::to_string(std::size(printed)) + " sets; " + std::to_string(feasible) + " of " +
                std::to_string(n) + " pushes planned with one arm.\n";
  t.markdown += table15_markdown(executed);
  t.more_csv["table15"] = table15_csv(executed);
  return t;
}

namespace {

// A coaching session on Fig 62's box (taller than long and wide) at Exp 1B's {560, 100, -460}
// mm: the teacher pushes it to the left at points spread over its right face. The session is
// synthetic; a push succeeds (the box slides instead of tipping or turning, the quasi-static
// pushing rule) below the tipping height (depth / 2) / mu and within a quarter of the face's
// width of its middle. mu = 0.3: a cardboard box on a laminate table.
constexpr double kTableFriction = 0.3;
struct CoachingSession {
  Box box{"box", Vec3(56, 10, -46), Vec3(10, 10, 20), "yellow"};
  std::vector<PushAttempt> attempts;
};

CoachingSession coaching_session() {
  CoachingSession s;
  std::mt19937_64 rng(2013);  // the bundled sets' seed
  std::normal_distribution<double> jitter(0, 0.3);
  const Vec3 size = s.box.size;
  const double tip = size.y() / 2 / kTableFriction, half_width = size.x() / 4;
  for (double lateral = -4.5; lateral <= 4.51; lateral += 1.5)
    for (double height = 1; height <= 19.01; height += 2) {
      const Vec3 rel(lateral + jitter(rng), -size.y() / 2, height + jitter(rng));
      const Vec3 point = s.box.position + rel;
      s.attempts.push_back({point, rel.z() < tip && std::abs(rel.x()) <= half_width});
    }
  return s;
}

// Fig 64 as printed (mm): mean {588.27, -475.20} over (x, z), the box's centre {560, 100, -460}.
const double kPrintedMean[2] = {58.827 - 56.0, -47.520 + 46.0};  // cm from the centre
const double kPrintedCov[3] = {15.108, -2.433232, 12.648};       // cm^2: xx, xz, zz

}  // namespace

ExperimentTable experiment_1b(const RobotModel& robot) {
  const std::vector<DemoSet> sets = read_demo_sets(data_path("demos"));
  ExperimentTable t;
  t.id = "1b";
  const CoachingSession session = coaching_session();
  const PushPointModel model = fit_push_points(session.attempts, session.box);
  for (const PushAttempt& a : session.attempts)
    t.rows.push_back({{"part", "attempt"}, {"point", to_json(a.point)}, {"success", a.success}});
  const Eigen::Matrix3d& c = model.covariance;
  t.markdown =
      "# Experiment 1B: push points from physical coaching (Figs 63-64)\n\n"
      "Coaching session (synthetic, box 10 x 10 x 20 cm at {56, 10, -46}): " +
      std::to_string(model.successes) + " successful and " + std::to_string(model.failures) +
      " failed pushes.\n\n| | mean x - xc | mean z - zc | var x | cov xz | var z "
      "|\n|---|---|---|---|---|---|\n"
      "| this run | " +
      num(model.offset.x(), 2) + " | " + num(model.offset.z(), 2) + " | " + num(c(0, 0), 2) +
      " | " + num(c(0, 2), 2) + " | " + num(c(2, 2), 2) + " |\n| Fig 64 | " +
      num(kPrintedMean[0], 2) + " | " + num(kPrintedMean[1], 2) + " | " + num(kPrintedCov[0], 2) +
      " | " + num(kPrintedCov[1], 2) + " | " + num(kPrintedCov[2], 2) + " |\n\n";
  t.csv = "part,name,x,y,z,success\n";
  for (const PushAttempt& a : session.attempts)
    t.csv += "attempt,," + num(a.point.x(), 2) + "," + num(a.point.y(), 2) + "," +
             num(a.point.z(), 2) + "," + (a.success ? "1" : "0") + "\n";
  // The bundled coaching sets: every coached push is an attempt (teach's coaching model).
  t.markdown +=
      "| coached set | pushes | successes | mean from centre | push offset from face "
      "|\n|---|---|---|---|---|\n";
  std::vector<Behavior> learned = {
      learn_behavior("reaching", set_files(bundled_set(sets, "reaching_coaching")), {}).behavior};
  for (const char* name : {"pushing_left_coaching", "pushing_right_coaching"}) {
    const DemoSet& set = bundled_set(sets, name);
    const Lesson lesson = learn_behavior(set.behavior, set_files(set), {});
    learned.push_back(lesson.behavior);
    const Json coaching = Json::parse(lesson.behavior.original_model).value("coaching", Json());
    t.rows.push_back({{"part", "coached set"}, {"set", name}, {"coaching", coaching}});
    if (!lesson.coaching) continue;
    const Vec3 face = JsonField(coaching, name, "coaching").at("push_offset").vec3();
    t.markdown += "| " + std::string(name) + " | " + std::to_string(set.demonstrations.size()) +
                  " | " + std::to_string(lesson.coaching->successes) + " | " +
                  vec(lesson.coaching->offset) + " | " + vec(face) + " |\n";
    t.csv += "coached set," + std::string(name) + "," + num(face.x(), 2) + "," + num(face.y(), 2) +
             "," + num(face.z(), 2) + "," + std::to_string(lesson.coaching->successes) + "\n";
  }
  // Generation (Fig 65): push at the session's mean, as an offset from the pushed face's centre.
  PlanOptions options;
  options.task_defaults.push_offset = model.offset + Vec3(0, session.box.size.y() / 2, 0);
  options.task_defaults.direction = "left";
  const Plan plan = plan_task(with_terminals(learned), {}, {}, robot, scene_with(session.box),
                              "experiment 1b", parse_command("push the box to the left"), options);
  Task task = options.task_defaults;
  task.target = session.box;
  const Vec3 contact = push_contact(task);
  t.rows.push_back({{"part", "generation"},
                    {"decision", to_string(plan.decision)},
                    {"attempts", attempts_json(plan)},
                    {"push_point", to_json(contact)},
                    {"message", plan.message}});
  t.markdown += "\nPush to the left at the learned point " + vec(contact) + " (centre " +
                vec(session.box.centre()) + "): " + to_string(plan.decision) + " (" +
                verdicts(plan) + ").\n";
  Json cov = Json::array();
  for (int r = 0; r < 3; ++r) cov.push_back({c(r, 0), c(r, 1), c(r, 2)});
  t.summary = {{"successes", model.successes},
               {"failures", model.failures},
               {"mean", to_json(model.mean)},
               {"offset_from_centre", to_json(model.offset)},
               {"covariance", cov},
               {"push_point", to_json(contact)},
               {"decision", to_string(plan.decision)},
               {"fig64",
                {{"offset_xz", {kPrintedMean[0], kPrintedMean[1]}},
                 {"covariance_xz", {kPrintedCov[0], kPrintedCov[1], kPrintedCov[2]}}}}};
  return t;
}

}  // namespace cogil

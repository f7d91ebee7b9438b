// Experiment 1B: the push points of a physical coaching session (Figs 62-65).
#include <random>

#include "core/files.h"
#include "experiments/common.h"
#include "experiments/learning_experiments.h"
#include "experiments/printed.h"
#include "language/command.h"

namespace cogil {

using namespace experiment;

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

// Fig 64 over the pushed face (x across it, z up): the Gaussian of this run, the printed one at
// its offset from its box's centre (as the fit's table compares them), and the coached box.
std::vector<Table> fig64_data(const Box& box, const PushPointModel& model) {
  Table gaussian("1b_gaussian", "", {"fit", "mean x", "mean z", "var x", "cov xz", "var z"});
  const Eigen::Matrix3d& c = model.covariance;
  gaussian.add({"this run", model.mean.x(), model.mean.z(), c(0, 0), c(0, 2), c(2, 2)});
  const std::array<double, 2>& offset = printed().fig64_offset_xz;
  const std::array<double, 3>& cov = printed().fig64_covariance;
  gaussian.add({"Fig 64", box.centre().x() + offset[0], box.centre().z() + offset[1], cov[0],
                cov[1], cov[2]});
  Table face("1b_box", "",
             {"x", "y", "z", "length x", "width y", "height z", "pushed face y", "direction"});
  face.add({box.position.x(), box.position.y(), box.position.z(), box.size.x(), box.size.y(),
            box.size.z(), box.min_corner().y(), "left"});
  return {std::move(gaussian), std::move(face)};
}

}  // namespace

ExperimentReport experiment_1b(const RobotModel& robot) {
  const std::vector<DemoSet> sets = read_demo_sets(data_path("demos"));
  ExperimentReport r{"1b", "Experiment 1B: push points from physical coaching (Figs 63-64)"};
  const CoachingSession session = coaching_session();
  const PushPointModel model = fit_push_points(session.attempts, session.box).value();
  Table attempts("1b_attempts", "The coaching session's pushes", {"x", "y", "z", "success"});
  for (const PushAttempt& a : session.attempts) {
    r.rows.push_back({{"part", "attempt"}, {"point", to_json(a.point)}, {"success", a.success}});
    attempts.add({Cell(a.point.x(), 2), Cell(a.point.y(), 2), Cell(a.point.z(), 2), a.success});
  }
  const Eigen::Matrix3d& c = model.covariance;
  const std::array<double, 2>& mean64 = printed().fig64_offset_xz;
  const std::array<double, 3>& cov64 = printed().fig64_covariance;
  Table fit("1b", "The Gaussian of the successful push points (Fig 64)",
            {"fit", "mean x - xc", "mean z - zc", "var x", "cov xz", "var z"});
  fit.add({"this run", Cell(model.offset.x(), 2), Cell(model.offset.z(), 2), Cell(c(0, 0), 2),
           Cell(c(0, 2), 2), Cell(c(2, 2), 2)});
  fit.add({"Fig 64", Cell(mean64[0], 2), Cell(mean64[1], 2), Cell(cov64[0], 2), Cell(cov64[1], 2),
           Cell(cov64[2], 2)});
  fit.notes = {"Coaching session (synthetic, box 10 x 10 x 20 cm at {56, 10, -46}): " +
               std::to_string(model.successes) + " successful and " +
               std::to_string(model.failures) + " failed pushes."};
  // The bundled coaching sets: every coached push is an attempt (teach's coaching model).
  Table coached(
      "1b_coached", "The bundled coaching sets",
      {"coached set", "pushes", "successes", "mean from centre", "push offset from face"});
  std::vector<Behavior> learned = {
      learn_behavior("reaching", set_files(bundled_set(sets, "reaching_coaching")), {}).behavior};
  for (const char* name : {"pushing_left_coaching", "pushing_right_coaching"}) {
    const DemoSet& set = bundled_set(sets, name);
    const Lesson lesson = learn_behavior(set.behavior, set_files(set), {});
    learned.push_back(lesson.behavior);
    const Json coaching = Json::parse(lesson.behavior.original_model).value("coaching", Json());
    r.rows.push_back({{"part", "coached set"}, {"set", name}, {"coaching", coaching}});
    if (!lesson.coaching) continue;
    const Vec3 face = JsonField(coaching, name, "coaching").at("push_offset").vec3();
    coached.add({name, set.demonstrations.size(), lesson.coaching->successes,
                 vec(lesson.coaching->offset), vec(face)});
  }
  // Generation (Fig 65): push at the session's mean, as an offset from the pushed face's centre.
  PlanOptions options;
  options.task_defaults.push_offset = model.offset + Vec3(0, session.box.size.y() / 2, 0);
  options.task_defaults.direction = Direction::left;
  const Plan plan = plan_task(with_terminals(learned), {}, {}, robot, scene_with(session.box),
                              "experiment 1b", parse_command("push the box to the left"), options);
  Task task = options.task_defaults;
  task.target = session.box;
  const Vec3 contact = push_contact(task, direction_vector(task.direction));
  r.rows.push_back({{"part", "generation"},
                    {"decision", decision_of(plan)},
                    {"attempts", attempts_json(plan)},
                    {"push_point", to_json(contact)},
                    {"message", plan.message}});
  coached.notes = {"Push to the left at the learned point " + vec(contact) + " (centre " +
                   vec(session.box.centre()) + "): " + decision_of(plan) + " (" + verdicts(plan) +
                   ")."};
  Json cov = Json::array();
  for (int i = 0; i < 3; ++i) cov.push_back({c(i, 0), c(i, 1), c(i, 2)});
  r.summary = {
      {"successes", model.successes},
      {"failures", model.failures},
      {"mean", to_json(model.mean)},
      {"offset_from_centre", to_json(model.offset)},
      {"covariance", cov},
      {"push_point", to_json(contact)},
      {"decision", decision_of(plan)},
      {"fig64",
       {{"offset_xz", {mean64[0], mean64[1]}}, {"covariance_xz", {cov64[0], cov64[1], cov64[2]}}}}};
  r.tables = {std::move(fit), std::move(coached), std::move(attempts)};
  r.figure_data = fig64_data(session.box, model);
  return r;
}

}  // namespace cogil

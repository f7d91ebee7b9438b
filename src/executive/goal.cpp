#include "executive/goal.h"

#include "core/error.h"

namespace cogil {

const Box& find_target(const Scene& scene, const std::string& scene_file, const Command& command) {
  if (const Box* box = scene.find_object(command.object)) return *box;
  if ((command.object == "object" || command.object.empty()) && scene.objects.size() == 1)
    return scene.objects.front();
  std::string names;
  for (const Box& b : scene.objects) names += (names.empty() ? "" : ", ") + b.name;
  throw_input_error(scene_file, "objects", "'" + command.object + "'",
                    "is not in the scene (it has: " + (names.empty() ? "nothing" : names) + ")");
}

BehaviorSequence sequence_behaviors(const std::vector<Behavior>& all,
                                    const SequenceResult& sequence) {
  BehaviorSequence out;
  out.reserve(sequence.sequence.size());
  for (const std::string& name : sequence.sequence)
    for (const Behavior& b : all)
      if (b.name == name) out.push_back(&b);
  return out;
}

std::string what(const Rehearsal& r) {
  std::string s = describe(r.verdict);
  if (r.verdict == Verdict::collision_object || r.verdict == Verdict::collision_obstacle ||
      r.verdict == Verdict::collision_arm)
    s += " (" + r.link + " against " + r.obstacle + ")";
  if (r.via_point >= 0) s += " at via point " + std::to_string(r.via_point) + " of " + r.behavior;
  return s;
}

std::string what(const Attempt& a) {
  return a.skipped.empty() ? what(a.rehearsal) : a.skipped;
}

std::string task_words(const Command& c) {
  std::string s = c.verb.empty() ? c.goal : c.verb + " the " + c.object;
  const std::string d = to_string(c.direction);
  if (c.direction == Direction::left || c.direction == Direction::right) s += " to the " + d;
  if (c.direction == Direction::forward || c.direction == Direction::backward) s += " " + d;
  return s;
}

Task goal_task(const PlanOptions& options, const Command& goal, const Box& target,
               const Scene& scene) {
  Task task = options.task_defaults;
  task.target = target;
  task.direction = goal.direction;
  task.obstacles = scene.obstacles;
  task.avoid_obstacles = goal.wants("avoid", "obstacles");
  return task;
}

void ask_to_be_taught(Plan& plan, const Command& command, const SequenceResult& sequence) {
  plan.decision = Decision::learn;
  plan.missing = command.learning ? std::vector<std::string>{command.goal} : sequence.missing;
  plan.message =
      command.learning ? "Please show me how to do '" + command.goal + "'."
      : plan.missing.empty()
          ? "I cannot build a behavior sequence: " + sequence.reason + "."
          : "I have not learned '" + plan.missing.front() + "' yet. Please demonstrate it.";
}

}  // namespace cogil

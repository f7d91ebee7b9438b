#include <cmath>

#include "core/error.h"
#include "motion/task.h"
#include "primitives/dmp.h"
#include "primitives/gripper.h"
#include "primitives/potential_field.h"
#include "primitives/reproduction.h"
#include "primitives/rhythmic_dmp.h"

namespace cogil {

Vec3 direction_vector(const std::string& direction) {
  if (direction == "right") return -Vec3::UnitY();
  if (direction == "left") return Vec3::UnitY();
  if (direction == "forward") return Vec3::UnitX();
  if (direction == "backward") return -Vec3::UnitX();
  throw_input_error("task", "direction", "'" + direction + "'",
                    "is not right, left, forward or backward");
}

Vec3 push_contact(const Task& task) {
  const Vec3 d = direction_vector(task.direction);
  const Vec3 half = task.target.size / 2;
  Vec3 contact = task.target.centre() - d.cwiseProduct(half);
  return contact + task.push_offset;
}

namespace {

bool is_push(const Behavior& b) {
  return b.name.rfind("pushing", 0) == 0;
}

// The point a behavior's post-result "minimize the distance between the hand and the
// object-related position" refers to, given the behavior that follows.
Vec3 related_position(const Behavior* next, const Task& task, const Vec3& hand) {
  if (next && is_push(*next) && !task.direction.empty())
    return push_contact(task) - direction_vector(task.direction) * task.clearance;
  if (next && (next->post == static_cast<int>(Condition::object_in_hand) ||
               next->pre == static_cast<int>(Condition::minimize_distance)))
    return task.target.centre() + Vec3(0, 0, task.target.size.z() / 2);  // the grasp point on top
  if (next) return task.target.centre() + Vec3(0, 0, task.target.size.z() / 2);
  return hand;
}

Trajectory attract(const Vec3& from, const Vec3& to, const Task& task, double grip,
                   GenerationMethod method, double speed) {
  RolloutSpec spec;
  spec.start = from;
  spec.goal = to;
  spec.tau = std::max(0.5, (to - from).norm() / speed);
  spec.dt = task.dt;
  spec.duration = 1.5 * spec.tau;
  spec.gripper = grip;
  if (method == GenerationMethod::potential_field && !task.obstacles.empty()) {
    std::vector<BoxObstacle> boxes;
    for (const Box& b : task.obstacles) boxes.push_back(box_obstacle(b));
    return potential_field(spec, boxes);
  }
  Trajectory t = rollout(attractor({}, spec.tau), spec);
  t.points.back() = to;  // the executor is sent the goal itself as the last via point
  return t;
}

void append(Trajectory& to, const Trajectory& more) {
  const double t0 = to.empty() ? 0 : to.times.back();
  for (std::size_t i = to.empty() ? 0 : 1; i < more.size(); ++i)
    to.push_back(t0 + more.times[i] - more.times.front(), more.points[i], more.gripper[i]);
}

// A reach toward a push point beside the target comes in from above the target's top, so the hand
// does not sweep through the target on its way (the straight attractor of eqs 66-67 would).
Trajectory reach(const Vec3& from, const Vec3& to, const Task& task, double grip,
                 GenerationMethod method, bool before_push) {
  const double above = task.target.max_corner().z() + task.clearance;
  if (!before_push || to.z() >= above) return attract(from, to, task, grip, method, task.speed);
  const Vec3 over(to.x(), to.y(), std::max(above, from.z()));
  Trajectory t = attract(from, over, task, grip, method, task.speed);
  append(t, attract(over, to, task, grip, method, task.speed));
  return t;
}

Trajectory learned_dmp(const Behavior& b, const Vec3& from, const Vec3& to, const Task& task,
                       double grip, bool avoid) {
  const Json json = Json::parse(b.original_model);
  const Dmp dmp = parse_dmp(JsonField(json.contains("dmp") ? json["dmp"] : json,
                                      "behavior '" + b.name + "'", "original_model"));
  RolloutSpec spec = demonstrated_spec(dmp);
  spec.start = from;
  // A behavior whose post-result sets no goal of its own (the yo-yo motion {3, 1, 3}) ends where
  // its demonstrations did, relative to where it starts.
  spec.goal = to == from ? Vec3(from + dmp.goal - dmp.start) : to;
  spec.dt = task.dt;
  spec.gripper = grip;
  if (avoid && !task.obstacles.empty()) {
    std::vector<BoxObstacle> boxes;
    for (const Box& o : task.obstacles) boxes.push_back(box_obstacle(o));
    return rollout_avoiding(dmp, spec, boxes);
  }
  return rollout(dmp, spec);
}

}  // namespace

std::vector<BehaviorMotion> generate_motion(const std::vector<Behavior>& sequence, const Task& task,
                                            const Vec3& start_hand) {
  std::vector<const Behavior*> steps;
  for (const Behavior& b : sequence)
    if (!b.is_terminal()) steps.push_back(&b);
  std::vector<BehaviorMotion> motions;
  Vec3 hand = start_hand;
  double grip = 0;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const Behavior& b = *steps[i];
    const Behavior* next = i + 1 < steps.size() ? steps[i + 1] : nullptr;
    const bool avoid = task.avoid_obstacles && !task.obstacles.empty();
    BehaviorMotion m;
    m.behavior = b.name;
    m.method =
        method_for(b.internal, b.post, avoid, b.pre == static_cast<int>(Condition::object_in_hand));
    const int in_hand = static_cast<int>(Condition::object_in_hand);
    m.holds_target = b.pre == in_hand;
    m.touches_target = m.holds_target || b.post == in_hand || (next && next->post == in_hand);
    Vec3 goal = hand;
    if (is_push(b)) {
      m.pushes_target = true;
      m.push_direction = direction_vector(b.name.substr(std::string("pushing ").size()));
      goal = hand + m.push_direction * (task.clearance + task.push_distance);
    } else if (b.post == static_cast<int>(Condition::minimize_distance)) {
      goal = related_position(next, task, hand);
      if (b.name == "lifting") goal = hand + Vec3(0, 0, 15);
      if (b.name == "dropping") goal = hand - Vec3(0, 0, 10);
      goal += task.compensation;  // eq 30: Goal_new = Goal_original + error
    }
    switch (m.method) {
      case GenerationMethod::close_gripper:
      case GenerationMethod::open_gripper:
        grip = m.method == GenerationMethod::close_gripper ? 1 : 0;
        m.trajectory = gripper_motion(hand, grip > 0.5, 1.0, task.dt);
        break;
      case GenerationMethod::dmp:
      case GenerationMethod::potential_field_dmp:
        m.trajectory = b.original_model.empty()
                           ? attract(hand, goal, task, grip, m.method,
                                     m.pushes_target ? task.push_speed : task.speed)
                           : learned_dmp(b, hand, goal, task, grip,
                                         m.method == GenerationMethod::potential_field_dmp);
        break;
      case GenerationMethod::rhythmic_dmp:
      case GenerationMethod::reproduction:
        if (!b.original_model.empty()) {
          m.trajectory = learned_dmp(b, hand, hand, task, grip, false);
          break;
        }
        [[fallthrough]];
      default:
        m.trajectory = m.pushes_target
                           ? attract(hand, goal, task, grip, m.method, task.push_speed)
                           : reach(hand, goal, task, grip, m.method, next && is_push(*next));
    }
    hand = m.trajectory.points.back();
    motions.push_back(std::move(m));
  }
  return motions;
}

}  // namespace cogil

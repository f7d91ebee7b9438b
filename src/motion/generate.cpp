#include <cmath>

#include "core/error.h"
#include "motion/task.h"
#include "primitives/dmp.h"
#include "primitives/gripper.h"
#include "primitives/potential_field.h"
#include "primitives/reproduction.h"
#include "primitives/rhythmic_dmp.h"

namespace cogil {

Vec3 push_contact(const Task& task, const Vec3& direction) {
  const Vec3 half = task.target.size / 2;
  return task.target.centre() - direction.cwiseProduct(half) + task.push_offset;
}

Vec3 push_direction(const Behavior& b, const Task& task) {
  if (b.pre != Condition::minimize_distance || b.post != Condition::minimize_distance)
    return Vec3::Zero();
  if (task.direction != Direction::none) return direction_vector(task.direction);
  if (!b.models.displacement) return Vec3::Zero();
  const Vec3 flat(b.models.displacement->x(), b.models.displacement->y(), 0);
  return flat.norm() > 1e-9 ? Vec3(flat / flat.norm()) : Vec3::Zero();
}

namespace {

bool is_push(const Behavior& b, const Task& task) {
  return !push_direction(b, task).isZero();
}

// The point a behavior's post-result "minimize the distance between the hand and the
// object-related position" refers to, given the behavior that follows.
Vec3 related_position(const Behavior* next, const Task& task) {
  if (next && is_push(*next, task)) {
    const Vec3 d = push_direction(*next, task);
    return push_contact(task, d) - d * task.clearance;
  }
  return task.target.centre() + Vec3(0, 0, task.target.size.z() / 2);  // on top
}

// The obstacles as the field sees them: grown by the hand's clearance on every side.
std::vector<BoxObstacle> field_obstacles(const Task& task) {
  std::vector<BoxObstacle> boxes;
  for (const Box& b : task.obstacles) {
    BoxObstacle grown = box_obstacle(b);
    grown.size += Vec3::Constant(2 * task.hand_clearance);
    boxes.push_back(grown);
  }
  return boxes;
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
  if (method == GenerationMethod::potential_field && !task.obstacles.empty())
    return potential_field(spec, field_obstacles(task));
  Trajectory t = rollout(attractor({}, spec.tau), spec);
  t.points.back() = to;  // the executor is sent the goal itself as the last via point
  return t;
}

void append(Trajectory& to, const Trajectory& more) {
  const double t0 = to.empty() ? 0 : to.times.back();
  to.reserve(to.size() + more.size());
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

Trajectory learned_dmp(const Dmp& dmp, const Vec3& from, const Vec3& to, const Task& task,
                       double grip, bool avoid) {
  RolloutSpec spec = demonstrated_spec(dmp);
  spec.start = from;
  // A behavior whose post-result sets no goal of its own (the yo-yo motion {3, 1, 3}) ends where
  // its demonstrations did, relative to where it starts.
  spec.goal = to == from ? Vec3(from + dmp.goal - dmp.start) : to;
  spec.dt = task.dt;
  spec.gripper = grip;
  if (avoid && !task.obstacles.empty()) return rollout_avoiding(dmp, spec, field_obstacles(task));
  return rollout(dmp, spec);
}

// Eqs 19-22 from the hand, on the demonstrated limit cycle, with the demonstrated period and
// amplitude, for as many cycles as were demonstrated.
Trajectory rhythmic(const RhythmicDmp& dmp, int cycles, const Vec3& from, const Task& task,
                    double grip) {
  RhythmicSpec spec = demonstrated_spec(dmp);
  spec.anchor = from - dmp.start_offset;  // the rollout starts at anchor + r * start_offset
  spec.dt = task.dt;
  spec.duration = std::max(1, cycles) * dmp.period;
  spec.gripper = grip;
  return rollout(dmp, spec);
}

}  // namespace

std::vector<BehaviorMotion> generate_motion(const std::vector<Behavior>& sequence, const Task& task,
                                            const Vec3& hand) {
  BehaviorSequence steps;
  steps.reserve(sequence.size());
  for (const Behavior& b : sequence) steps.push_back(&b);
  return generate_motion(steps, task, hand);
}

std::vector<BehaviorMotion> generate_motion(const BehaviorSequence& sequence, const Task& task,
                                            const Vec3& start_hand) {
  BehaviorSequence steps;
  steps.reserve(sequence.size());
  for (const Behavior* b : sequence)
    if (!b->is_terminal()) steps.push_back(b);
  std::vector<BehaviorMotion> motions;
  motions.reserve(steps.size());
  Vec3 hand = start_hand;
  double grip = 0;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const Behavior& b = *steps[i];
    const Behavior* next = i + 1 < steps.size() ? steps[i + 1] : nullptr;
    const bool avoid = task.avoid_obstacles && !task.obstacles.empty();
    BehaviorMotion m;
    m.behavior = b.name;
    m.features = b.features();
    const bool in_hand = b.pre == Condition::object_in_hand;
    m.method = method_for(b.internal, b.post, avoid, in_hand, b.models.rhythmic.has_value());
    m.holds_target = in_hand;
    m.touches_target = m.holds_target || b.post == Condition::object_in_hand ||
                       (next && next->post == Condition::object_in_hand);
    Vec3 goal = hand;
    if (is_push(b, task)) {
      m.pushes_target = true;
      m.push_direction = push_direction(b, task);
      goal = hand + m.push_direction * (task.clearance + task.push_distance);
    } else if (b.post == Condition::minimize_distance) {
      // Toward the object, or as far as the demonstrations moved the hand when that and not the
      // object set their goal; eq 30: Goal_new = Goal_original + error.
      const auto& moved = b.models.displacement;
      goal = (moved ? Vec3(hand + *moved) : related_position(next, task)) + task.compensation;
    } else if (b.post == Condition::keep_distance) {
      goal = related_position(nullptr, task) + Vec3(0, 0, task.keep_distance) + task.compensation;
    } else if (in_hand && b.models.displacement) {
      goal = hand + *b.models.displacement;  // the object moves with the hand
    }
    switch (m.method) {
      case GenerationMethod::close_gripper:
      case GenerationMethod::open_gripper:
        grip = m.method == GenerationMethod::close_gripper ? 1 : 0;
        m.trajectory = gripper_motion(hand, grip > 0.5, 1.0, task.dt);
        break;
      case GenerationMethod::dmp:
      case GenerationMethod::potential_field_dmp:
        m.trajectory = !b.models.dmp
                           ? attract(hand, goal, task, grip, m.method,
                                     m.pushes_target ? task.push_speed : task.speed)
                           : learned_dmp(*b.models.dmp, hand, goal, task, grip,
                                         m.method == GenerationMethod::potential_field_dmp);
        break;
      case GenerationMethod::rhythmic_dmp:
        if (b.models.rhythmic) {
          m.trajectory = rhythmic(*b.models.rhythmic, b.models.cycles, hand, task, grip);
          break;
        }
        [[fallthrough]];
      case GenerationMethod::reproduction:
        if (b.models.reproduction && m.method == GenerationMethod::reproduction) {
          m.trajectory = reproduce(*b.models.reproduction, task.dt, hand, grip);
          break;
        }
        if (b.models.dmp) {
          m.trajectory = learned_dmp(*b.models.dmp, hand, hand, task, grip, false);
          break;
        }
        [[fallthrough]];
      default:
        m.trajectory = m.pushes_target
                           ? attract(hand, goal, task, grip, m.method, task.push_speed)
                           : reach(hand, goal, task, grip, m.method, next && is_push(*next, task));
    }
    hand = m.trajectory.points.back();
    motions.push_back(std::move(m));
  }
  return motions;
}

}  // namespace cogil

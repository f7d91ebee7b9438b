// motion: generating the motion of a behavior sequence (Chapter III, "Motion Trajectories
// Generation"): each behavior by its Table 5 method, one after another from where the previous
// one ended, with the task's parameters.
#pragma once

#include <string>
#include <vector>

#include "core/types.h"
#include "memory/behavior.h"
#include "primitives/generation_method.h"
#include "primitives/trajectory.h"

namespace cogil {

// The task parameters θ of eq 52 that generation needs.
struct Task {
  Box target;
  Direction direction = Direction::none;
  std::vector<Box> obstacles;
  bool avoid_obstacles = false;  // the command's "while avoiding obstacles"
  double push_distance = 3.0;    // cm the tool point travels past the pushed face (the target
                                 // then moves this plus the hand's radius, about 7 cm)
  double clearance = 6.0;        // cm between the hand and the face it will push, before the push
  // cm above the target's top where post-result 2 ("keep the distance between the hand and the
  // target position") holds the hand: eq 49's d0, the generalization's 15 cm standoff.
  double keep_distance = 15.0;
  Vec3 push_offset = Vec3::Zero();   // coaching (Exp. 1B): push point relative to the face centre
  Vec3 compensation = Vec3::Zero();  // eq 30: the stored error added to every goal
  double speed = 25.0;               // cm/s: sets tau from the distance to travel
  // cm/s of a push (tau = distance / push_speed). The attractor's speed peaks early, and a box
  // struck fast slides on after the hand stops: pushed at 25 cm/s the simulated box of Exp. 3A's
  // location 1 went 14.6 cm for the rehearsal's 7.0; at 8 cm/s it goes 7.06 (12: 7.85).
  double push_speed = 8.0;
  double dt = 0.1;  // s between via points
  // cm the arm's hand reaches around the tool point (its capsule's radius, plus any margin the
  // rehearsal keeps): the potential field (eq 73, Appendix B) steers the tool point around each
  // obstacle grown by this much, so the hand, not only its tool point, clears it.
  double hand_clearance = 0.0;
};

// One behavior's share of the motion.
struct BehaviorMotion {
  std::string behavior;  // its name, for reports
  Features features;
  GenerationMethod method = GenerationMethod::attractor;
  Trajectory trajectory;
  bool pushes_target = false;   // the hand may touch the target, which then moves
  bool touches_target = false;  // the hand closes on the target: the reach to a grasp, the grasp
  bool holds_target = false;    // the target is in hand (pre-condition 3) and moves with it
  Vec3 push_direction = Vec3::Zero();
};

// Where the pushing hand touches the target when pushing it along `direction` (a unit vector):
// the centre of the face opposite the direction, at half the target's height, shifted by the
// coaching offset.
Vec3 push_contact(const Task& task, const Vec3& direction);

// A behavior that starts with the hand at the object and ends with it there (pre-condition and
// post-result 1) moves the object with the hand: it pushes, along the command's direction or,
// when the command gives none, the way its demonstrations moved. Zero when it does not push.
Vec3 push_direction(const Behavior& behavior, const Task& task);

// A behavior sequence as the executive plans it: the library's own behaviors, not copies of them
// (their learned models), which must outlive it.
using BehaviorSequence = std::vector<const Behavior*>;

// The motion of `sequence` (its "starting" and "ending" are skipped) for a hand starting at
// `hand`. Learned models stored with a behavior are used where its method needs them.
std::vector<BehaviorMotion> generate_motion(const BehaviorSequence& sequence, const Task& task,
                                            const Vec3& hand);
std::vector<BehaviorMotion> generate_motion(const std::vector<Behavior>& sequence, const Task& task,
                                            const Vec3& hand);

}  // namespace cogil

// tools/demos: a seeded generator of human-like demonstrations (teachers, styles, depth-camera
// noise).
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "core/types.h"

namespace cogil {

// A demonstrator's habits. Fig 42: teachers start from different places and move with different
// styles, yet reach the same goal.
struct TeacherStyle {
  std::string name = "t1";
  double pace = 1.0;                   // duration multiplier: > 1 slower
  double arc_height = 0;               // cm: bulge of a reach at mid-path, 0 = straight
  Vec3 arc_direction = Vec3(0, 0, 1);  // the bulge's direction (normalized when used)
  double tremor = 0.3;                 // cm: slow physiological sway, per axis
};

// How the hand is observed. Defaults: a Kinect at 30 Hz, 3 mm lateral and 6 mm depth jitter
// (depth along the robot's x axis: the camera faces the teacher), 2% dropped frames, 2 ms
// timestamp jitter.
struct SensorModel {
  std::string source = "observation";
  double rate = 30;             // Hz
  double lateral_jitter = 0.3;  // cm, y and z
  double depth_jitter = 0.6;    // cm, x
  double drop_rate = 0.02;
  double time_jitter = 0.002;  // s
};

// One part of a scripted motion. The hand moves from wherever the previous part left it.
struct MotionPart {
  enum class Kind { move, hold, stroke };
  Kind kind = Kind::hold;
  double duration = 0.5;      // s
  int grip = 0;               // gripper state during the part (0 open, 1 closed)
  Vec3 to = Vec3::Zero();     // move: destination (minimum-jerk profile)
  double amplitude = 0;       // stroke: depth of a yo-yo throw, cm (down, then back up)
  Vec3 drift = Vec3::Zero();  // stroke: where the hand has moved to by the stroke's end
  bool arc = false;           // move: bulge by the teacher's arc (free reaches, not pushes)
};

class DemoGenerator {
 public:
  explicit DemoGenerator(std::uint64_t seed, SensorModel sensor = {});

  // Renders a script: samples, sensor noise, and the target's start and end (the object moves
  // rigidly with the hand while the gripper is closed, and is pushed along when the hand ends in
  // contact with it, see push()).
  Demonstration render(const TeacherStyle& teacher, Arm arm, const Vec3& start,
                       const std::vector<MotionPart>& script, const Box& object);

  // Behaviors of Chapter IV. `object` stands on the table (CONTRACT.md's box convention).
  Demonstration reaching(const TeacherStyle& t, Arm arm, const Vec3& start, const Box& object);
  // Pushing along `direction` (unit, horizontal) by `distance` cm: the hand starts at the face
  // opposite the direction and the object ends `distance` cm further.
  Demonstration pushing(const TeacherStyle& t, Arm arm, const Box& object, const Vec3& direction,
                        double distance);
  Demonstration grasping(const TeacherStyle& t, Arm arm, const Box& object);
  Demonstration releasing(const TeacherStyle& t, Arm arm, const Box& object);
  Demonstration lifting(const TeacherStyle& t, Arm arm, const Box& object, double height);
  // Experiment 2's sequence: reaching, grasping, yo-yo motion (lift and two throws).
  Demonstration yoyo_playing(const TeacherStyle& t, Arm arm, const Vec3& start, const Box& yoyo);
  // Figs 95-96: `cycles` yo-yo motions in one demonstration, the yo-yo in hand throughout.
  Demonstration cyclic_yoyo(const TeacherStyle& t, Arm arm, const Box& yoyo, int cycles);

  double uniform(double lo, double hi);
  double normal(double sigma);

 private:
  std::vector<MotionPart> yoyo_throws(int count, double amplitude, double period);

  std::mt19937_64 rng_;  // specified bit-exactly by the standard: the same sets everywhere
  SensorModel sensor_;
};

// The grasp point of a hand holding `object`: its centre, where the palm closes around it.
Vec3 grasp_point(const Box& object);

}  // namespace cogil

// tools/demos: a human skeleton model driven through known hand paths, written as the streams a
// body tracker records (Kinect v1 CSV, Azure Kinect offline-processor JSON, BVH), with the
// trackers' noise, dropouts and time-stamp jitter. The test data of `cogil acquire`.
//
// The model (an adult, cm): shoulders 38 apart, upper arm 30, forearm 27, wrist to hand centre 8,
// the teacher facing the sensor 2.2 m away with the sensor 40 cm below the shoulders. A hand path
// in the robot base frame becomes the teacher's wrist by the inverse of Appendix A's mapping
// (off the robot's shoulder, divided by the robot's arm length over the teacher's, onto the
// teacher's shoulder of the same arm); the elbow hangs down and out (two-link IK), and the hand
// is bent below the forearm by an angle that varies over the demonstration (a known eq 10).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/types.h"

namespace cogil {

struct HumanModel {
  double shoulder_half_width = 19, upper_arm = 30, forearm = 27, hand = 8;  // cm
  Vec3 sensor_in_body = Vec3(220, 0, -40);  // cm: where the sensor is, in the body frame
  double arm() const { return upper_arm + forearm; }
};

// One frame of the model: every joint in the teacher's body frame (cm, origin midway between
// the shoulders), by Kinect v1 joint name.
struct SkeletonPose {
  double t = 0;
  std::map<std::string, Vec3> joints;
  int grip = 0;                      // the tracker's hand state of the moving arm: 0 open, 1 closed
  Vec3 orientation = Vec3::UnitX();  // the true eq 10 direction, unit, body (= robot) axes
};

// The robot side of the inverse mapping.
struct RobotArmFrame {
  Vec3 shoulder = Vec3(0, -25, 0);  // cm, robot base frame
  double arm_length = 60;           // cm, shoulder to tool point
};

// Poses at the demonstration's sample times (plus `t0`), the moving arm = demo.arm.
std::vector<SkeletonPose> drive_skeleton(const Demonstration& demo, const RobotArmFrame& robot,
                                         const HumanModel& model = {}, double t0 = 0);

struct TrackerNoise {
  double sigma = 0;        // cm, Gaussian per joint and axis
  double lost_frames = 0;  // share of frames with no skeleton at all
  double time_jitter = 0;  // s, Gaussian on the time stamps (kept increasing)
  std::vector<std::pair<double, double>> outages;  // [begin, end) s: the arm's joints lost
  std::uint64_t seed = 1;
};

struct StreamOptions {
  Arm arm = Arm::right;
  bool hand_state = true;         // Kinect CSV: write Open/Closed on the hand line
  std::string bvh_order = "ZXY";  // the rotation channels' order
  double bvh_unit_cm = 1;         // centimetres per BVH unit (100: metres)
  HumanModel model;
};

void write_kinect_csv(const std::vector<SkeletonPose>& poses, const TrackerNoise& noise,
                      const StreamOptions& options, const std::string& path);
void write_azure_json(const std::vector<SkeletonPose>& poses, const TrackerNoise& noise,
                      const StreamOptions& options, const std::string& path);
// BVH frames are regular: Frame Time is the poses' mean interval (no dropouts, no stamps).
void write_bvh(const std::vector<SkeletonPose>& poses, const TrackerNoise& noise,
               const StreamOptions& options, const std::string& path);

// A reach of the right hand toward `box` (30 samples a second), its start varying with `seed`.
Demonstration reaching_path(std::uint64_t seed, const Box& box);
// A recording session: `count` reaches toward `box` one after another, the hand resting 0.6 s where
// each ended and 0.3 s where the next starts; each reach's window (stream seconds) and hand path.
struct RecordedSession {
  std::vector<Demonstration> paths;
  std::vector<SkeletonPose> poses;
  std::vector<std::pair<double, double>> windows;
};
RecordedSession reaching_session(int count, const Box& box, const RobotArmFrame& robot);
// The teacher's timed cues ("TIME SENTENCE" lines) for it: "I am ready" and "Stop recording" around
// each window; with `dialogue` also Appendix E's announcement of `behavior`, the ordinals and the
// end of the demonstrations.
std::string session_cues(const RecordedSession& session, const std::string& behavior,
                         bool dialogue);

}  // namespace cogil

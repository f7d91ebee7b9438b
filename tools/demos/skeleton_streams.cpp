#include "tools/demos/skeleton_streams.h"

#include "tools/demos/generator.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <sstream>

namespace cogil {
namespace {

const char* side(Arm arm) {
  return arm == Arm::right ? "Right" : "Left";
}
double sign(Arm arm) {
  return arm == Arm::right ? -1 : 1;  // the body's y of that side
}

// The still body: torso, head, legs and the resting arm (hanging down).
std::map<std::string, Vec3> rest_pose(const HumanModel& m) {
  std::map<std::string, Vec3> j;
  j["ShoulderCenter"] = Vec3(0, 0, 3);
  j["Head"] = Vec3(0, 0, 25);
  j["Spine"] = Vec3(0, 0, -35);
  j["HipCenter"] = Vec3(0, 0, -55);
  for (Arm arm : kArms) {
    const std::string s = side(arm);
    const double y = sign(arm) * m.shoulder_half_width;
    j["Shoulder" + s] = Vec3(0, y, 0);
    j["Elbow" + s] = Vec3(0, y * 1.05, -m.upper_arm);
    j["Wrist" + s] = Vec3(0, y * 1.05, -m.arm());
    j["Hand" + s] = Vec3(0, y * 1.05, -m.arm() - m.hand);
    j["Hip" + s] = Vec3(0, sign(arm) * 10, -55);
    j["Knee" + s] = Vec3(0, sign(arm) * 10, -100);
    j["Ankle" + s] = Vec3(0, sign(arm) * 10, -140);
    j["Foot" + s] = Vec3(10, sign(arm) * 10, -145);
  }
  return j;
}

Vec3 sample_at(const Demonstration& d, std::size_t i) {
  return d.samples[i].hand;
}

// Eq 6 per layout (rows: body axes in sensor axes), written here from each SDK's documented
// frame and not taken from the readers, so a reader with a wrong frame fails the tests.
Eigen::Matrix3d kinect_R() {
  Eigen::Matrix3d r;
  r << 0, 0, -1, -1, 0, 0, 0, 1, 0;
  return r;
}
Eigen::Matrix3d azure_R() {
  Eigen::Matrix3d r;
  r << 0, 0, -1, 1, 0, 0, 0, -1, 0;
  return r;
}
Eigen::Matrix3d bvh_R() {  // BVH: Y up, the performer facing +Z, its left +X
  Eigen::Matrix3d r;
  r << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  return r;
}

struct Noisy {
  explicit Noisy(const TrackerNoise& n) : noise(n), rng(n.seed) {}
  Vec3 jitter() {
    std::normal_distribution<double> g(0, noise.sigma);
    return noise.sigma > 0 ? Vec3(g(rng), g(rng), g(rng)) : Vec3::Zero();
  }
  bool lose_frame() {
    return std::uniform_real_distribution<double>(0, 1)(rng) < noise.lost_frames;
  }
  bool arm_lost(double t) const {
    for (const auto& [b, e] : noise.outages)
      if (t >= b && t < e) return true;
    return false;
  }
  double stamp(double t, double previous) {
    std::normal_distribution<double> g(0, noise.time_jitter);
    const double s = noise.time_jitter > 0 ? t + g(rng) : t;
    return std::max(s, previous + 1e-4);
  }
  TrackerNoise noise;
  std::mt19937_64 rng;
};

bool arm_joint(const std::string& name, Arm arm) {
  const std::string s = side(arm);
  return name == "Shoulder" + s || name == "Elbow" + s || name == "Wrist" + s || name == "Hand" + s;
}

}  // namespace

std::vector<SkeletonPose> drive_skeleton(const Demonstration& demo, const RobotArmFrame& robot,
                                         const HumanModel& m, double t0) {
  const double scale = robot.arm_length / m.arm();
  const Arm arm = demo.arm;
  const std::string s = side(arm);
  const double duration = std::max(1e-6, demo.samples.back().t - demo.samples.front().t);
  std::vector<SkeletonPose> poses;
  for (std::size_t i = 0; i < demo.samples.size(); ++i) {
    SkeletonPose pose;
    pose.t = t0 + demo.samples[i].t;
    pose.grip = demo.samples[i].grip;
    pose.joints = rest_pose(m);
    const Vec3 shoulder = pose.joints["Shoulder" + s];
    Vec3 wrist = shoulder + (sample_at(demo, i) - robot.shoulder) / scale;  // eq 9 inverted
    // Two-link IK: the elbow on its circle, toward down and out.
    Vec3 reach = wrist - shoulder;
    const double d =
        std::clamp(reach.norm(), std::abs(m.upper_arm - m.forearm) + 1e-3, m.arm() - 1e-3);
    const Vec3 u = reach.normalized();
    wrist = shoulder + d * u;
    const double a = (m.upper_arm * m.upper_arm - m.forearm * m.forearm + d * d) / (2 * d);
    const double r = std::sqrt(std::max(0.0, m.upper_arm * m.upper_arm - a * a));
    Vec3 v = Vec3(0, sign(arm) * 0.5, -1) - u * u.dot(Vec3(0, sign(arm) * 0.5, -1));
    if (v.norm() < 1e-6) v = Vec3(1, 0, 0) - u * u.x();
    const Vec3 elbow = shoulder + a * u + r * v.normalized();
    // The hand bent below the forearm by 10-30 degrees, varying over the demonstration.
    const Vec3 f = (wrist - elbow).normalized();
    Vec3 n = Vec3(0, 0, -1) - f * f.dot(Vec3(0, 0, -1));
    if (n.norm() < 1e-6) n = Vec3(1, 0, 0) - f * f.x();
    const double phase = (demo.samples[i].t - demo.samples.front().t) / duration;
    const double bend = (20 + 10 * std::sin(2 * std::numbers::pi * phase)) * std::numbers::pi / 180;
    pose.orientation = (std::cos(bend) * f + std::sin(bend) * n.normalized()).normalized();
    pose.joints["Elbow" + s] = elbow;
    pose.joints["Wrist" + s] = wrist;
    pose.joints["Hand" + s] = wrist + m.hand * pose.orientation;
    poses.push_back(pose);
  }
  return poses;
}

void write_kinect_csv(const std::vector<SkeletonPose>& poses, const TrackerNoise& noise,
                      const StreamOptions& o, const std::string& path) {
  Noisy rnd(noise);
  std::ofstream out(path);
  out << "# Kinect skeleton stream (camera space, metres): written by cogil's test-data tool\n"
      << "time_s,joint,x,y,z,state,hand_state\n";
  const Eigen::Matrix3d rt = kinect_R().transpose();
  double previous = -1e9;
  for (const SkeletonPose& p : poses) {
    if (rnd.lose_frame()) continue;  // no skeleton this frame
    const double t = rnd.stamp(p.t, previous);
    previous = t;
    const bool lost = rnd.arm_lost(p.t);
    for (const auto& [name, at] : p.joints) {
      const Vec3 q = (rt * (at - o.model.sensor_in_body) + rnd.jitter()) / 100;
      const bool gone = lost && arm_joint(name, o.arm);
      std::string hand;
      if (o.hand_state && name == std::string("Hand") + side(o.arm))
        hand = gone ? "NotTracked" : p.grip ? "Closed" : "Open";
      char line[200];
      std::snprintf(line, sizeof line, "%.4f,%s,%.5f,%.5f,%.5f,%s,%s\n", t, name.c_str(), q.x(),
                    q.y(), q.z(), gone ? "NotTracked" : "Tracked", hand.c_str());
      out << line;
    }
  }
}

void write_azure_json(const std::vector<SkeletonPose>& poses, const TrackerNoise& noise,
                      const StreamOptions& o, const std::string& path) {
  using nlohmann::json;
  Noisy rnd(noise);
  json doc = {
      {"k4abt_sdk_version", "1.1.2"}, {"source_file", "synthetic"}, {"start_offset_usec", 0}};
  json names = json::array();
  for (const char* n :
       {"PELVIS",        "SPINE_NAVEL",    "SPINE_CHEST",    "NECK",        "CLAVICLE_LEFT",
        "SHOULDER_LEFT", "ELBOW_LEFT",     "WRIST_LEFT",     "HAND_LEFT",   "HANDTIP_LEFT",
        "THUMB_LEFT",    "CLAVICLE_RIGHT", "SHOULDER_RIGHT", "ELBOW_RIGHT", "WRIST_RIGHT",
        "HAND_RIGHT",    "HANDTIP_RIGHT",  "THUMB_RIGHT",    "HIP_LEFT",    "KNEE_LEFT",
        "ANKLE_LEFT",    "FOOT_LEFT",      "HIP_RIGHT",      "KNEE_RIGHT",  "ANKLE_RIGHT",
        "FOOT_RIGHT",    "HEAD",           "NOSE",           "EYE_LEFT",    "EAR_LEFT",
        "EYE_RIGHT",     "EAR_RIGHT"})
    names.push_back(n);
  doc["joint_names"] = names;
  const auto place = [](const std::map<std::string, Vec3>& j, const std::string& n) -> Vec3 {
    const auto kinect = [](const std::string& stem, const std::string& s) {
      return stem + (s == "LEFT" ? "Left" : "Right");
    };
    const auto us = n.find('_');
    const std::string stem = n.substr(0, us), s = us == std::string::npos ? "" : n.substr(us + 1);
    const Vec3 up(0, 0, 1), forward(1, 0, 0);
    const Vec3 head = j.at("Head");
    if (n == "PELVIS") return j.at("HipCenter");
    if (n == "SPINE_NAVEL") return j.at("Spine");
    if (n == "SPINE_CHEST") return (j.at("Spine") + j.at("ShoulderCenter")) / 2;
    if (n == "NECK") return j.at("ShoulderCenter") + 5 * up;
    if (n == "HEAD") return head;
    if (n == "NOSE") return head + 9 * forward - 2 * up;
    const double y = s == "LEFT" ? 1 : -1;
    if (stem == "EYE") return head + 8 * forward + Vec3(0, 3 * y, 1);
    if (stem == "EAR") return head + Vec3(0, 7 * y, 0);
    if (stem == "CLAVICLE") return (j.at("ShoulderCenter") + j.at(kinect("Shoulder", s))) / 2;
    if (stem == "HANDTIP") {
      const Vec3 w = j.at(kinect("Wrist", s)), h = j.at(kinect("Hand", s));
      return h + (h - w);
    }
    if (stem == "THUMB") return j.at(kinect("Hand", s)) + Vec3(2, 3 * y, 0);
    static const std::map<std::string, std::string> same = {
        {"SHOULDER", "Shoulder"}, {"ELBOW", "Elbow"}, {"WRIST", "Wrist"}, {"HAND", "Hand"},
        {"HIP", "Hip"},           {"KNEE", "Knee"},   {"ANKLE", "Ankle"}, {"FOOT", "Foot"}};
    return j.at(kinect(same.at(stem), s));
  };
  const Eigen::Matrix3d rt = azure_R().transpose();
  const std::string arm_suffix = o.arm == Arm::right ? "_RIGHT" : "_LEFT";
  json frames = json::array();
  double previous = -1e9;
  for (std::size_t f = 0; f < poses.size(); ++f) {
    const SkeletonPose& p = poses[f];
    const double t = rnd.stamp(p.t, previous);
    previous = t;
    json frame = {{"frame_id", f}, {"timestamp_usec", std::llround(t * 1e6)}};
    json bodies = json::array();
    if (!rnd.lose_frame()) {  // a lost frame: no body
      const bool lost = rnd.arm_lost(p.t);
      json positions = json::array(), confidence = json::array();
      for (const auto& n : names) {
        const std::string name = n.get<std::string>();
        const Vec3 q = (rt * (place(p.joints, name) - o.model.sensor_in_body) + rnd.jitter()) * 10;
        positions.push_back({std::round(q.x() * 100) / 100, std::round(q.y() * 100) / 100,
                             std::round(q.z() * 100) / 100});
        const bool arm =
            name.size() > arm_suffix.size() &&
            name.compare(name.size() - arm_suffix.size(), arm_suffix.size(), arm_suffix) == 0 &&
            name.rfind("HANDTIP", 0) != 0 && name.rfind("THUMB", 0) != 0 &&
            name.rfind("HIP", 0) != 0 && name.rfind("KNEE", 0) != 0 &&
            name.rfind("ANKLE", 0) != 0 && name.rfind("FOOT", 0) != 0 &&
            name.rfind("EYE", 0) != 0 && name.rfind("EAR", 0) != 0 &&
            name.rfind("CLAVICLE", 0) != 0;
        confidence.push_back(lost && arm ? 0 : 2);
      }
      json body = {{"body_id", 1}, {"joint_positions", positions}};
      if (!noise.outages.empty()) body["joint_confidence_levels"] = confidence;
      bodies.push_back(body);
    }
    frame["num_bodies"] = bodies.size();
    frame["bodies"] = bodies;
    frames.push_back(frame);
  }
  doc["frames"] = frames;
  std::ofstream(path) << doc.dump() << "\n";
}

void write_bvh(const std::vector<SkeletonPose>& poses, const TrackerNoise& noise,
               const StreamOptions& o, const std::string& path) {
  Noisy rnd(noise);
  const Eigen::Matrix3d rt = bvh_R().transpose();  // body -> BVH axes
  const HumanModel& m = o.model;
  const double u = 1 / o.bvh_unit_cm;
  const Vec3 hips_world(0, 100, 0);
  const auto rest = rest_pose(m);
  const auto world = [&](const Vec3& body) { return Vec3(rt * body); };
  // T-pose offsets (BVH axes, cm): arms straight out to the sides.
  const Vec3 spine = world(rest.at("Spine") - rest.at("HipCenter"));
  const Vec3 chest = world(rest.at("ShoulderCenter") - rest.at("Spine"));
  const Vec3 head = world(rest.at("Head") - rest.at("ShoulderCenter"));
  const int a0 = o.bvh_order[0] - 'X', a1 = o.bvh_order[1] - 'X', a2 = o.bvh_order[2] - 'X';
  std::ofstream out(path);
  const auto v3 = [&](const Vec3& v) {
    char text[96];
    std::snprintf(text, sizeof text, "%.4f %.4f %.4f", v.x() * u, v.y() * u, v.z() * u);
    return std::string(text);
  };
  const std::string rot = std::string(1, o.bvh_order[0]) + "rotation " + o.bvh_order[1] +
                          "rotation " + o.bvh_order[2] + "rotation";
  out << "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition "
      << rot << "\n  JOINT Spine\n  {\n    OFFSET " << v3(spine) << "\n    CHANNELS 3 " << rot
      << "\n    JOINT Spine1\n    {\n      OFFSET " << v3(chest) << "\n      CHANNELS 3 " << rot
      << "\n      JOINT Head\n      {\n        OFFSET " << v3(head) << "\n        CHANNELS 3 "
      << rot << "\n        End Site\n        {\n          OFFSET 0 " << 10 * u
      << " 0\n        }\n      }\n";
  for (Arm arm : kArms) {
    const std::string s = side(arm);
    const Vec3 out_dir = world(Vec3(0, sign(arm), 0));
    const Vec3 clavicle = world(rest.at("Shoulder" + s) - rest.at("ShoulderCenter")) / 2;
    out << "      JOINT " << s << "Shoulder\n      {\n        OFFSET " << v3(clavicle)
        << "\n        CHANNELS 3 " << rot << "\n        JOINT " << s
        << "Arm\n        {\n          OFFSET " << v3(clavicle) << "\n          CHANNELS 3 " << rot
        << "\n          JOINT " << s << "ForeArm\n          {\n            OFFSET "
        << v3(out_dir * m.upper_arm) << "\n            CHANNELS 3 " << rot << "\n            JOINT "
        << s << "Hand\n            {\n              OFFSET " << v3(out_dir * m.forearm)
        << "\n              CHANNELS 3 " << rot
        << "\n              End Site\n              {\n                OFFSET "
        << v3(out_dir * m.hand) << "\n              }\n            }\n          }\n        }\n"
        << "      }\n";
  }
  out << "    }\n  }\n}\nMOTION\nFrames: " << poses.size() << "\n";
  const double dt =
      poses.size() > 1 ? (poses.back().t - poses.front().t) / double(poses.size() - 1) : 1.0 / 30;
  char text[64];
  std::snprintf(text, sizeof text, "Frame Time: %.6f\n", dt);
  out << text;
  const auto euler = [&](const Eigen::Matrix3d& r) {
    const Vec3 e = r.eulerAngles(a0, a1, a2) * 180 / std::numbers::pi;
    char t[96];
    std::snprintf(t, sizeof t, " %.5f %.5f %.5f", e.x(), e.y(), e.z());
    return std::string(t);
  };
  for (const SkeletonPose& p : poses) {
    std::string line = v3(hips_world) + euler(Eigen::Matrix3d::Identity()) +
                       euler(Eigen::Matrix3d::Identity()) + euler(Eigen::Matrix3d::Identity()) +
                       euler(Eigen::Matrix3d::Identity());
    for (Arm arm : kArms) {
      const std::string s = side(arm);
      const Vec3 out_dir = world(Vec3(0, sign(arm), 0));
      const Vec3 sh = world(p.joints.at("Shoulder" + s)) + rnd.jitter();
      const Vec3 el = world(p.joints.at("Elbow" + s)) + rnd.jitter();
      const Vec3 wr = world(p.joints.at("Wrist" + s)) + rnd.jitter();
      const Vec3 ha = world(p.joints.at("Hand" + s)) + rnd.jitter();
      const Eigen::Matrix3d g_arm =
          Eigen::Quaterniond::FromTwoVectors(out_dir, el - sh).toRotationMatrix();
      const Eigen::Matrix3d g_fore =
          Eigen::Quaterniond::FromTwoVectors(out_dir, wr - el).toRotationMatrix();
      const Eigen::Matrix3d g_hand =
          Eigen::Quaterniond::FromTwoVectors(out_dir, ha - wr).toRotationMatrix();
      line += euler(Eigen::Matrix3d::Identity()) + euler(g_arm) +
              euler(g_arm.transpose() * g_fore) + euler(g_fore.transpose() * g_hand);
    }
    out << line << "\n";
  }
}

Demonstration reaching_path(std::uint64_t seed, const Box& box) {
  DemoGenerator g(seed, SensorModel{"observation", 30, 0, 0, 0, 0});
  return g.reaching({"t1", 1.0, 8, Vec3(0, 0, 1), 0.3}, Arm::right,
                    Vec3(15 + double(seed % 3) * 4, -30, -25), box);
}

RecordedSession reaching_session(int count, const Box& box, const RobotArmFrame& robot) {
  const auto reach = [&](std::uint64_t seed) { return reaching_path(seed, box); };
  RecordedSession out;
  double t0 = 0.5;
  for (int k = 1; k <= count; ++k) {
    out.paths.push_back(reach(static_cast<std::uint64_t>(k)));
    const auto poses = drive_skeleton(out.paths.back(), robot, {}, t0);
    out.windows.push_back({poses.front().t, poses.back().t});
    out.poses.insert(out.poses.end(), poses.begin(), poses.end());
    const SkeletonPose next =
        drive_skeleton(reach(static_cast<std::uint64_t>(k + 1)), robot).front();
    for (int i = 1; i <= 27; ++i) {
      SkeletonPose rest = i <= 18 ? poses.back() : next;
      rest.t = poses.back().t + i / 30.0;
      out.poses.push_back(rest);
    }
    t0 = out.poses.back().t + 1.0 / 30;
  }
  return out;
}

std::string session_cues(const RecordedSession& s, const std::string& behavior, bool dialogue) {
  std::ostringstream out;
  out.precision(10);
  out << "# time (s) and what the teacher said\n";
  if (dialogue) out << "0.0 I will show you how to use the " << behavior << " behavior\n";
  const char* ordinal[] = {"first", "second", "third", "fourth", "fifth"};
  for (std::size_t i = 0; i < s.windows.size(); ++i) {
    if (dialogue)
      out << s.windows[i].first - 0.1 << " That's the " << ordinal[std::min<std::size_t>(i, 4)]
          << " demonstration\n";
    out << s.windows[i].first << " I am ready\n" << s.windows[i].second << " Stop recording\n";
  }
  if (dialogue) out << s.windows.back().second + 0.5 << " That's the end of the demonstrations\n";
  return out.str();
}

}  // namespace cogil

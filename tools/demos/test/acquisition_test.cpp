// Appendix A's acquisition end to end: known hand paths driven through a human skeleton model,
// written as Kinect, Azure Kinect and BVH streams (with and without the trackers' noise,
// dropouts and time-stamp jitter), read back by perception and mapped onto the robot's shoulder.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/files.h"
#include "core/test/cli_run.h"
#include "learning/demo_sets.h"
#include "learning/features.h"
#include "perception/render.h"
#include "robot/test/robot_test_util.h"
#include "teaching/acquire.h"
#include "tools/demos/generator.h"
#include "tools/demos/skeleton_streams.h"

namespace cogil {
namespace {

constexpr double kPi = 3.14159265358979323846;

RobotArmFrame robot_frame(Arm arm) {
  return {test::isac().arm(arm).shoulder, test::isac().workspace(arm).length_arm};
}

const Box kBox{"box", Vec3(40, -40, -46), Vec3(18, 18, 12), "yellow"};

// A clean hand path (no sensor noise, no drops) of a reach, about 2 s at 30 Hz.
Demonstration clean_reach(Arm arm = Arm::right, std::uint64_t seed = 7) {
  SensorModel exact{"observation", 30, 0, 0, 0, 0};
  DemoGenerator g(seed, exact);
  const Box box = arm == Arm::right ? kBox : Box{"box", Vec3(40, 40, -46), kBox.size, "yellow"};
  const Vec3 start = arm == Arm::right ? Vec3(15, -30, -25) : Vec3(15, 30, -25);
  return g.reaching({"t1", 1.0, 8, Vec3(0, 0, 1), 0.3}, arm, start, box);
}

// The hand path at time t (linear between samples).
Vec3 truth_at(const Demonstration& d, double t) {
  const auto& s = d.samples;
  if (t <= s.front().t) return s.front().hand;
  for (std::size_t i = 1; i < s.size(); ++i)
    if (t <= s[i].t) {
      const double a = (t - s[i - 1].t) / (s[i].t - s[i - 1].t);
      return (1 - a) * s[i - 1].hand + a * s[i].hand;
    }
  return s.back().hand;
}

Vec3 truth_orientation(const std::vector<SkeletonPose>& poses, double t) {
  const SkeletonPose* best = &poses.front();
  for (const SkeletonPose& p : poses)
    if (std::abs(p.t - t) < std::abs(best->t - t)) best = &p;
  return best->orientation;
}

struct Errors {
  double rms = 0, orientation_rms = 0, orientation_max = 0;
  std::size_t samples = 0;
};

// The acquisition against the path it was written from (stream times = path times + t0).
Errors compare(const Acquisition& a, const Demonstration& path,
               const std::vector<SkeletonPose>& poses, double t0 = 0) {
  Errors e;
  for (const AcquiredSample& s : a.samples) {
    e.rms += (s.hand - truth_at(path, s.t - t0)).squaredNorm();
    const double c = std::clamp(s.orientation.dot(truth_orientation(poses, s.t)), -1.0, 1.0);
    const double deg = std::acos(c) * 180 / kPi;
    e.orientation_rms += deg * deg;
    e.orientation_max = std::max(e.orientation_max, deg);
  }
  e.samples = a.samples.size();
  e.rms = std::sqrt(e.rms / double(e.samples));
  e.orientation_rms = std::sqrt(e.orientation_rms / double(e.samples));
  return e;
}

enum class Layout { kinect, azure, bvh };
const char* extension(Layout l) {
  return l == Layout::kinect ? ".csv" : l == Layout::azure ? ".json" : ".bvh";
}

std::string write_stream(Layout layout, const std::vector<SkeletonPose>& poses,
                         const TrackerNoise& noise, const StreamOptions& options,
                         const std::string& stem) {
  const std::string path = stem + extension(layout);
  if (layout == Layout::kinect) write_kinect_csv(poses, noise, options, path);
  if (layout == Layout::azure) write_azure_json(poses, noise, options, path);
  if (layout == Layout::bvh) write_bvh(poses, noise, options, path);
  return path;
}

Acquisition acquire(const std::string& path, Arm arm, double bvh_unit = 0) {
  AcquisitionOptions o;
  o.robot_shoulder = test::isac().arm(arm).shoulder;
  o.robot_arm_length = test::isac().workspace(arm).length_arm;
  return acquire_arm(read_skeleton(path, {arm, bvh_unit}), o);
}

class EachLayout : public ::testing::TestWithParam<Layout> {};

TEST_P(EachLayout, NoiseFreeHandPathComesBackWithinOneCentimetre) {
  test::TempDir dir("acq_clean");
  for (Arm arm : kArms) {
    const Demonstration path = clean_reach(arm);
    const auto poses = drive_skeleton(path, robot_frame(arm));
    StreamOptions options;
    options.arm = arm;
    const Acquisition a = acquire(write_stream(GetParam(), poses, {}, options, dir / "s"), arm);
    const Errors e = compare(a, path, poses);
    EXPECT_EQ(e.samples, path.samples.size());
    EXPECT_LT(e.rms, 1.0) << to_string(arm);
    EXPECT_LT(e.orientation_max, 5.0) << to_string(arm);
    EXPECT_NEAR(a.teacher_arm_length, HumanModel{}.arm(), 0.2);
    std::printf("[ measure ] %s %s noise-free: RMS %.3f cm, orientation max %.2f deg\n",
                extension(GetParam()), to_string(arm), e.rms, e.orientation_max);
  }
}

TEST_P(EachLayout, NoisyHandPathComesBackWithinTheTrackersNoise) {
  test::TempDir dir("acq_noisy");
  const Demonstration path = clean_reach();
  const auto poses = drive_skeleton(path, robot_frame(Arm::right));
  TrackerNoise noise;
  noise.sigma = 0.4;  // 4 mm per joint and axis
  noise.time_jitter = GetParam() == Layout::bvh ? 0 : 0.002;
  noise.lost_frames = GetParam() == Layout::bvh ? 0 : 0.03;
  noise.seed = 11;
  const Acquisition a = acquire(write_stream(GetParam(), poses, noise, {}, dir / "s"), Arm::right);
  const Errors e = compare(a, path, poses);
  // One joint's noise, scaled onto the robot: the raw difference of two noisy joints (eqs 4-5)
  // has sqrt(2) times that; the filter must do better than the raw stream.
  const double one_joint = std::sqrt(3.0) * noise.sigma * a.scale;
  EXPECT_LT(e.rms, one_joint);
  EXPECT_LT(e.orientation_rms, 5.0);
  std::printf(
      "[ measure ] %s noise %.0f mm: RMS %.3f cm (one joint's noise %.3f cm), "
      "orientation RMS %.2f deg, bridged %d frames\n",
      extension(GetParam()), noise.sigma * 10, e.rms, one_joint, e.orientation_rms,
      a.bridged_frames);
}

INSTANTIATE_TEST_SUITE_P(Acquisition, EachLayout,
                         ::testing::Values(Layout::kinect, Layout::azure, Layout::bvh));

TEST(Acquisition, DropoutsUpToThreeTenthsOfASecondAreBridgedLongerOnesDropped) {
  test::TempDir dir("acq_gaps");
  const Demonstration path = clean_reach();
  const auto poses = drive_skeleton(path, robot_frame(Arm::right));
  const double mid = (path.samples.front().t + path.samples.back().t) / 2;
  for (Layout layout : {Layout::kinect, Layout::azure}) {
    TrackerNoise short_gap;  // 9 frames at 30 Hz: 0.3 s lost during the fastest part
    short_gap.outages = {{mid - 0.15 - 1e-3, mid + 0.15 - 1e-3}};
    const Acquisition a =
        acquire(write_stream(layout, poses, short_gap, {}, dir / "short"), Arm::right);
    EXPECT_EQ(a.bridged_frames, 9) << extension(layout);
    EXPECT_EQ(a.dropped_frames, 0);
    EXPECT_NEAR(a.longest_bridged_gap, 0.3, 0.01);
    EXPECT_EQ(a.samples.size(), path.samples.size());
    double bridged = 0;
    int n = 0;
    for (const AcquiredSample& s : a.samples)
      if (s.bridged) bridged += (s.hand - truth_at(path, s.t)).squaredNorm(), ++n;
    EXPECT_LT(std::sqrt(bridged / n), 1.5);  // cm over the bridged frames alone
    std::printf("[ measure ] %s 0.3 s outage: %d frames bridged, RMS over them %.3f cm\n",
                extension(layout), n, std::sqrt(bridged / n));

    TrackerNoise long_gap;  // 0.6 s: dropped, no samples made up there
    long_gap.outages = {{mid - 0.3 - 1e-3, mid + 0.3 - 1e-3}};
    const Acquisition b =
        acquire(write_stream(layout, poses, long_gap, {}, dir / "long"), Arm::right);
    EXPECT_EQ(b.bridged_frames, 0);
    EXPECT_EQ(b.dropped_frames, 18);
    for (const AcquiredSample& s : b.samples)
      EXPECT_FALSE(s.t > mid - 0.29 && s.t < mid + 0.29) << s.t;
  }
}

TEST(Acquisition, BvhInMetresAndAnyRotationOrderReadsTheSame) {
  test::TempDir dir("acq_bvh");
  const Demonstration path = clean_reach();
  const auto poses = drive_skeleton(path, robot_frame(Arm::right));
  for (const char* order : {"ZXY", "XYZ", "YZX"}) {
    StreamOptions options;
    options.bvh_order = order;
    options.bvh_unit_cm = 100;  // metres
    const Acquisition a =
        acquire(write_stream(Layout::bvh, poses, {}, options, dir / "m"), Arm::right);
    EXPECT_LT(compare(a, path, poses).rms, 1.0) << order;
  }
}

// RGB-D frames of the demonstration's scene at its start and end (the object where it stood).
std::string record_frames(const Demonstration& d, const std::string& folder) {
  std::filesystem::create_directories(folder);
  // Higher and farther back than the default camera: a box pushed 20 cm aside stays in view.
  const Camera camera = looking_at(Vec3(-20, 0, 100), Vec3(45, 0, -46));
  std::ofstream(folder + "/camera.json") << to_json(camera).dump();
  Json frames = Json::array();
  const double times[] = {d.samples.front().t, d.samples.back().t};
  const Vec3 where[] = {d.target.start, d.target.end};
  for (int i = 0; i < 2; ++i) {
    Scene scene;
    scene.objects = {Box{"box", where[i], d.target.size, "yellow"}};
    scene.obstacles = d.obstacles;
    const std::string rgb = "rgb_" + std::to_string(i) + ".png",
                      depth = "depth_" + std::to_string(i) + ".png";
    write_frame(render(scene, camera), folder + "/" + rgb, folder + "/" + depth);
    frames.push_back({{"t", times[i]}, {"rgb", rgb}, {"depth", depth}});
  }
  std::ofstream(folder + "/frames.json") << Json{{"frames", frames}}.dump();
  return folder;
}

// Table 27's comparison: the features a set generalizes to, taught from the hand paths directly
// and from the skeleton streams (noisy Kinect, hand state for the grip) acquired through frames.
TEST(Acquisition, TeachingFromAcquiredStreamsGivesTheSameFeatures) {
  test::TempDir dir("acq_features");
  for (const DemoSet& set : read_demo_sets(data_path("demos"))) {
    if (set.name != "reaching" && set.name != "pushing_left" && set.name != "pushing_right" &&
        set.name != "grasping" && set.name != "releasing")
      continue;
    std::vector<Demonstration> acquired;
    int k = 0;
    for (const Demonstration& d : set.demonstrations) {
      const std::string stem = dir / (set.name + std::to_string(++k));
      TrackerNoise noise;
      noise.sigma = 0.3;
      noise.seed = std::uint64_t(k);
      StreamOptions options;
      options.arm = d.arm;
      const auto poses = drive_skeleton(d, robot_frame(d.arm));
      AcquireInputs in{
          read_skeleton(write_stream(Layout::kinect, poses, noise, options, stem), {d.arm, 0}),
          track_objects(record_frames(d, stem + "_frames")),
          std::nullopt,
          d.behavior,
          d.teacher,
          0.3};
      acquired.push_back(acquire_demonstration(in, test::isac()).demonstration);
      EXPECT_LT((acquired.back().target.start - d.target.start).norm(), 1.5) << stem;
      EXPECT_LT((acquired.back().target.end - d.target.end).norm(), 1.5) << stem;
    }
    const FeatureScores direct = score(set.demonstrations), via = score(acquired);
    const Features a = generalize(direct), b = generalize(via);
    EXPECT_EQ(b.pre, a.pre) << set.name;
    EXPECT_EQ(b.internal, a.internal) << set.name;
    EXPECT_EQ(b.post, a.post) << set.name;
    double worst = 0;
    for (std::size_t i = 0; i < 4; ++i)
      worst = std::max(
          {worst, std::abs(direct.pre[i] - via.pre[i]), std::abs(direct.post[i] - via.post[i])});
    for (std::size_t i = 0; i < 3; ++i)
      worst = std::max(worst, std::abs(direct.internal[i] - via.internal[i]));
    std::printf("[ measure ] %s: features {%d, %d, %d} both ways, largest score difference %.3f\n",
                set.name.c_str(), to_int(b.pre), to_int(b.internal), to_int(b.post), worst);
  }
}

// The time is reported (README), not bounded: speed is for benchmarks, not timed tests.
TEST(Acquisition, TenSecondsAtThirtyHertzAreAcquiredWhole) {
  test::TempDir dir("acq_speed");
  Demonstration path = clean_reach();
  // Five reaches one after the other: about 10 s.
  Demonstration longer = path;
  longer.samples.clear();
  double offset = 0;
  while (offset < 10) {
    for (const Sample& s : path.samples)
      longer.samples.push_back({offset + s.t, s.hand, s.grip, std::nullopt});
    offset = longer.samples.back().t + 1.0 / 30;
  }
  const auto poses = drive_skeleton(longer, robot_frame(Arm::right));
  TrackerNoise noise;
  noise.sigma = 0.4;
  const std::string file = write_stream(Layout::azure, poses, noise, {}, dir / "ten");
  const auto start = std::chrono::steady_clock::now();
  const Acquisition a = acquire(file, Arm::right);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_GE(a.samples.back().t - a.samples.front().t, 10.0);
  std::printf("[ measure ] %.1f s at 30 Hz (%zu frames) read and acquired in %.1f ms\n",
              a.samples.back().t - a.samples.front().t, a.samples.size(), s * 1e3);
}

}  // namespace
}  // namespace cogil

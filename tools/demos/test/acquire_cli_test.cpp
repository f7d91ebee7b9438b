// `cogil acquire` and `cogil dialogue --skeleton --cues` on the binary: demonstrations in
// CONTRACT.md's format from skeleton streams, one per "I am ready" ... "Stop recording", and bad
// streams exit 2 naming the line or frame with nothing written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/files.h"
#include "core/test/cli_run.h"
#include "robot/robot_model.h"
#include "robot/test/robot_test_util.h"
#include "tools/demos/generator.h"
#include "tools/demos/skeleton_streams.h"

namespace cogil {
namespace {

const Box kRecordedBox{"box", Vec3(40, -40, -46), Vec3(18, 18, 12), "yellow"};

Demonstration reach(std::uint64_t seed) {
  DemoGenerator g(seed, SensorModel{"observation", 30, 0, 0, 0, 0});
  return g.reaching({"t1", 1.0, 8, Vec3(0, 0, 1), 0.3}, Arm::right,
                    Vec3(15 + double(seed % 3) * 4, -30, -25), kRecordedBox);
}

std::vector<SkeletonPose> poses_of(const Demonstration& d, double t0 = 0) {
  return drive_skeleton(
      d, {test::isac().arm(Arm::right).shoulder, test::isac().workspace(Arm::right).length_arm}, {},
      t0);
}

double rms(const Demonstration& got, const Demonstration& path) {
  double sum = 0;
  for (std::size_t i = 0; i < got.samples.size(); ++i)
    sum += (got.samples[i].hand - path.samples[i].hand).squaredNorm();
  return std::sqrt(sum / double(got.samples.size()));
}

std::string scene_file(const test::TempDir& dir) {
  std::ofstream(dir / "scene.json") << to_json(Scene{-46, {kRecordedBox}, {}}).dump();
  return dir / "scene.json";
}

TEST(AcquireCli, WritesADemonstrationWithItsOrientation) {
  test::TempDir dir("acq_cli");
  const Demonstration path = reach(1);
  write_kinect_csv(poses_of(path), {}, {}, dir / "s.csv");
  const test::CliRun r =
      test::run_cogil("acquire --skeleton " + (dir / "s.csv") + " --scene " + scene_file(dir) +
                      " --behavior reaching --out " + (dir / "d.json") + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const Json report = Json::parse(r.out);
  EXPECT_EQ(report["format"], "kinect");
  EXPECT_EQ(report["demonstrations"][0]["grip_from"], "hand_state");
  const Demonstration d = read_demonstration(dir / "d.json");
  EXPECT_EQ(d.behavior, "reaching");
  EXPECT_EQ(d.source, "observation");
  ASSERT_EQ(d.samples.size(), path.samples.size());
  EXPECT_LT(rms(d, path), 1.0);
  for (const Sample& s : d.samples) ASSERT_TRUE(s.orientation.has_value());
  EXPECT_EQ(d.target.start, kRecordedBox.position);
}

// A stream of three reaches with pauses between; the cues cut each one out.
struct ThreeReaches {
  std::vector<Demonstration> paths;
  std::vector<SkeletonPose> poses;
  std::vector<std::pair<double, double>> windows;
};
ThreeReaches three_reaches() {
  ThreeReaches out;
  double t0 = 0.5;
  for (std::uint64_t k = 1; k <= 3; ++k) {
    out.paths.push_back(reach(k));
    const auto poses = poses_of(out.paths.back(), t0);
    out.windows.push_back({poses.front().t, poses.back().t});
    out.poses.insert(out.poses.end(), poses.begin(), poses.end());
    // Between reaches the hand rests where it ended for 0.6 s, then where the next one starts.
    const SkeletonPose next = poses_of(reach(k + 1)).front();
    for (int i = 1; i <= 27; ++i) {
      SkeletonPose rest = i <= 18 ? poses.back() : next;
      rest.t = poses.back().t + i / 30.0;
      out.poses.push_back(rest);
    }
    t0 = out.poses.back().t + 1.0 / 30;
  }
  return out;
}

std::string cue_file(const test::TempDir& dir, const ThreeReaches& s, bool dialogue) {
  std::ofstream out(dir / "cues.txt");
  out.precision(10);
  out << "# time (s) and what the teacher said\n";
  if (dialogue) out << "0.0 I will show you how to use the reaching behavior\n";
  const char* ordinal[] = {"first", "second", "third"};
  for (std::size_t i = 0; i < s.windows.size(); ++i) {
    if (dialogue)
      out << s.windows[i].first - 0.1 << " That's the " << ordinal[i] << " demonstration\n";
    out << s.windows[i].first << " I am ready\n" << s.windows[i].second << " Stop recording\n";
  }
  if (dialogue) out << s.windows.back().second + 0.5 << " That's the end of the demonstrations\n";
  return dir / "cues.txt";
}

TEST(AcquireCli, CuesCutOneDemonstrationPerRecordingWindow) {
  test::TempDir dir("acq_cues");
  const ThreeReaches s = three_reaches();
  write_azure_json(s.poses, {}, {}, dir / "s.json");
  const test::CliRun r = test::run_cogil("acquire --skeleton " + (dir / "s.json") + " --scene " +
                                         scene_file(dir) + " --cues " + cue_file(dir, s, false) +
                                         " --out " + (dir / "demos") + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(Json::parse(r.out)["demonstrations"].size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const Demonstration d = read_demonstration(dir / ("demos/0" + std::to_string(i + 1) + ".json"));
    ASSERT_EQ(d.samples.size(), s.paths[i].samples.size()) << i;
    EXPECT_LT(rms(d, s.paths[i]), 1.0) << i;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "demos/04.json"));
}

TEST(AcquireCli, TheDialogueDrivenByAStreamLearnsFromEachWindow) {
  test::TempDir dir("acq_dialogue");
  const ThreeReaches s = three_reaches();
  write_kinect_csv(s.poses, {}, {}, dir / "s.csv");
  const test::CliRun r = test::run_cogil("dialogue --library " + (dir / "lib.db") + " --skeleton " +
                                         (dir / "s.csv") + " --scene " + scene_file(dir) +
                                         " --cues " + cue_file(dir, s, true) + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const Json out = Json::parse(r.out);
  int acquired = 0;
  for (const Json& turn : out["turns"]) acquired += turn.contains("acquired");
  EXPECT_EQ(acquired, 3);
  ASSERT_EQ(out["learned"].size(), 1u) << out.dump(1);
  EXPECT_EQ(out["learned"][0]["demonstrations"], 3);
  EXPECT_EQ(out["learned"][0]["features"]["post"], 1);  // reaching: the hand ends at the target
}

// Bad streams: exit 2, one line naming the file and the line or frame, nothing written.
void expect_rejected(const test::TempDir& dir, const std::string& stream,
                     const std::string& names) {
  const std::string out = dir / "never.json";
  const test::CliRun r = test::run_cogil("acquire --skeleton " + stream + " --scene " +
                                         scene_file(dir) + " --out " + out);
  EXPECT_EQ(r.status, 2) << stream << ": " << r.err;
  EXPECT_NE(r.err.find(stream), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(names), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}
void write_lines(const std::string& path, const std::vector<std::string>& lines) {
  std::ofstream out(path);
  for (const auto& l : lines) out << l << "\n";
}

TEST(AcquireCli, BadStreamsNameTheLineOrFrameAndWriteNothing) {
  test::TempDir dir("acq_bad");
  const auto poses = poses_of(reach(2));
  write_kinect_csv(poses, {}, {}, dir / "good.csv");
  write_bvh(poses, {}, {}, dir / "good.bvh");
  write_azure_json(poses, {}, {}, dir / "good.json");
  const auto csv = lines_of(dir / "good.csv");

  std::vector<std::string> no_shoulder;  // the arm's shoulder never appears
  for (const auto& l : csv)
    if (l.find("ShoulderRight") == std::string::npos) no_shoulder.push_back(l);
  write_lines(dir / "no_shoulder.csv", no_shoulder);
  expect_rejected(dir, dir / "no_shoulder.csv", "ShoulderRight");

  auto backwards = csv;                // a frame's time stamp earlier than the one before it
  const std::size_t at = 2 + 20 * 10;  // the first line of the 11th frame
  backwards[at].replace(0, backwards[at].find(','), "0.1000");
  write_lines(dir / "backwards.csv", backwards);
  expect_rejected(dir, dir / "backwards.csv", "line " + std::to_string(at + 1));

  std::ofstream(dir / "truncated.csv") << test::slurp(dir / "good.csv").substr(0, 5000 - 17);
  expect_rejected(dir, dir / "truncated.csv", "line ");

  std::string bvh = test::slurp(dir / "good.bvh");
  std::string broken = bvh;  // a joint without its opening brace
  broken.erase(broken.find('{', broken.find("JOINT RightForeArm")), 1);
  std::ofstream(dir / "broken.bvh") << broken;
  expect_rejected(dir, dir / "broken.bvh", "line ");
  std::ofstream(dir / "truncated.bvh") << bvh.substr(0, bvh.size() * 2 / 3);
  expect_rejected(dir, dir / "truncated.bvh", "frame ");

  std::string json = test::slurp(dir / "good.json");
  std::ofstream(dir / "truncated.json") << json.substr(0, json.size() / 2);
  expect_rejected(dir, dir / "truncated.json", "line 1");
  Json doc = Json::parse(json);  // time going backwards at frame 7
  doc["frames"][7]["timestamp_usec"] = 0;
  std::ofstream(dir / "backwards.json") << doc.dump();
  expect_rejected(dir, dir / "backwards.json", "frames[7].timestamp_usec");
  doc = Json::parse(json);
  doc["joint_names"][12] = "SHOULDER_R";
  std::ofstream(dir / "no_shoulder.json") << doc.dump();
  expect_rejected(dir, dir / "no_shoulder.json", "SHOULDER_RIGHT");
}

}  // namespace
}  // namespace cogil

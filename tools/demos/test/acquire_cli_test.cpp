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
  return reaching_path(seed, kRecordedBox);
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
RecordedSession three_reaches() {
  return reaching_session(
      3, kRecordedBox,
      {test::isac().arm(Arm::right).shoulder, test::isac().workspace(Arm::right).length_arm});
}

std::string cue_file(const test::TempDir& dir, const RecordedSession& s, bool dialogue) {
  std::ofstream(dir / "cues.txt") << session_cues(s, "reaching", dialogue);
  return dir / "cues.txt";
}

TEST(AcquireCli, CuesCutOneDemonstrationPerRecordingWindow) {
  test::TempDir dir("acq_cues");
  const RecordedSession s = three_reaches();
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
  const RecordedSession s = three_reaches();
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

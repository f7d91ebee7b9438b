// `cogil render` then `cogil perceive` on the binary: the scene file's objects come back from the
// PNG files, and bad files are exit status 2 with a line naming them.
#include <gtest/gtest.h>

#include <algorithm>

#include <nlohmann/json.hpp>

#include "core/test/cli_run.h"

namespace cogil {
namespace {

using nlohmann::json;

TEST(VisionCli, PerceivesWhatItRendered) {
  test::TempDir dir("vision");
  const json scene = {{"table_z", -46},
                      {"objects",
                       {{{"name", "box"},
                         {"position", {55, 20, -46}},
                         {"size", {18, 18, 12}},
                         {"color", "yellow"}}}},
                      {"obstacles",
                       {{{"name", "obstacle"},
                         {"position", {45, -15, -46}},
                         {"size", {5, 5, 20}},
                         {"color", "blue"}}}}};
  std::ofstream(dir / "scene.json") << scene.dump();
  const test::CliRun r = test::run_cogil("render --scene " + (dir / "scene.json") + " --out " +
                                         (dir / "view") + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json files = json::parse(r.out);
  const test::CliRun p =
      test::run_cogil("perceive --rgb " + files["rgb"].get<std::string>() + " --depth " +
                      files["depth"].get<std::string>() + " --camera " +
                      files["camera"].get<std::string>() + " --json");
  ASSERT_EQ(p.status, 0) << p.err;
  const json seen = json::parse(p.out);
  ASSERT_EQ(seen["objects"].size(), 2u) << p.out;
  for (const json& o : seen["objects"]) {
    const json& truth = o["color"] == "yellow" ? scene["objects"][0] : scene["obstacles"][0];
    ASSERT_TRUE(o["color"] == "yellow" || o["color"] == "blue") << o;
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(o["position"][i].get<double>(), truth["position"][i].get<double>(), 1.0) << o;
      EXPECT_NEAR(o["size"][i].get<double>(), truth["size"][i].get<double>(), 1.0) << o;
    }
  }
}

// Planning from what the camera sees decides as planning from the scene file: Exp. 3A's location 3
// (the right arm cannot push the box to the right, the left arm can).
TEST(VisionCli, PlansFromTheCamerasView) {
  test::TempDir dir("vision_plan");
  std::ofstream(dir / "scene.json")
      << R"({"table_z": -46, "objects": [{"name": "box", "position": [40, 25, -46],)"
      << R"( "size": [18, 18, 12], "color": "yellow"}]})";
  const std::string library = dir / "lib.db";
  for (const char* set : {"reaching", "pushing_right"}) {
    std::string behavior = set;
    std::replace(behavior.begin(), behavior.end(), '_', ' ');
    ASSERT_EQ(test::run_cogil("teach --library " + library + " --behavior \"" + behavior + "\" " +
                              test::demos(set) + "/*.json")
                  .status,
              0);
  }
  ASSERT_EQ(
      test::run_cogil("render --scene " + (dir / "scene.json") + " --out " + (dir / "view")).status,
      0);
  const std::string command = " --command \"push the box to the right\" --json";
  const test::CliRun from_file =
      test::run_cogil("plan --library " + library + " --scene " + (dir / "scene.json") + command);
  const test::CliRun from_view =
      test::run_cogil("plan --library " + library + " --view " + (dir / "view") + command);
  ASSERT_EQ(from_file.status, 0) << from_file.err;
  ASSERT_EQ(from_view.status, 0) << from_view.err;
  const json a = json::parse(from_file.out), b = json::parse(from_view.out);
  EXPECT_EQ(a["decision"], "left");
  EXPECT_EQ(b["decision"], a["decision"]);
  EXPECT_EQ(b["attempts"][0]["verdict"], a["attempts"][0]["verdict"]);
  // A view of an empty table has nothing to push: bad input, named.
  std::ofstream(dir / "empty.json") << R"({"table_z": -46, "objects": []})";
  ASSERT_EQ(
      test::run_cogil("render --scene " + (dir / "empty.json") + " --out " + (dir / "none")).status,
      0);
  const test::CliRun none =
      test::run_cogil("plan --library " + library + " --view " + (dir / "none") + command);
  EXPECT_EQ(none.status, 2);
  EXPECT_NE(none.err.find("no object"), std::string::npos) << none.err;
}

TEST(VisionCli, BadFilesAreExitStatusTwoNamingTheFile) {
  test::TempDir dir("vision_bad");
  std::ofstream(dir / "scene.json")
      << R"({"table_z": -46, "objects": [{"name": "box", "position": [40, 0, -46], "size": [18, 18, 12]}]})";
  ASSERT_EQ(
      test::run_cogil("render --scene " + (dir / "scene.json") + " --out " + (dir / "v")).status,
      0);
  std::ofstream(dir / "text.png") << "not a picture";
  const test::CliRun r =
      test::run_cogil("perceive --rgb " + (dir / "text.png") + " --depth " + (dir / "v/depth.png") +
                      " --camera " + (dir / "v/camera.json"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("text.png"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  std::ofstream(dir / "camera.json")
      << R"({"width": 640, "height": 480, "fx": 525, "fy": 525, "cx": 320, "cy": 240})";
  const test::CliRun c =
      test::run_cogil("perceive --rgb " + (dir / "v/rgb.png") + " --depth " +
                      (dir / "v/depth.png") + " --camera " + (dir / "camera.json"));
  EXPECT_EQ(c.status, 2);
  EXPECT_NE(c.err.find("position"), std::string::npos) << c.err;
}

}  // namespace
}  // namespace cogil

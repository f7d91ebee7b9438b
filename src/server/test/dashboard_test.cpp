// The dashboard over a real SQLite library and scene file: its API answers as the CLI does, the
// rehearsal view carries each arm's hand path, bad commands are 400, and the page is served over
// real HTTP on loopback.
#include "server/dashboard.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "core/test/cli_run.h"
#include "memory/library.h"
#include "robot/robot_model.h"
#include "server/test/served.h"
// Last: its <resolv.h> defines `_res`, a name Eigen's headers use.
#include <httplib.h>

namespace cogil {
namespace {

struct Files {
  test::TempDir dir{"dashboard"};
  DashboardOptions options;
  Files() {
    options.library = dir / "lib.db";
    options.scene = dir / "scene.json";
    BehaviorLibrary library(options.library);
    for (const Behavior& b : table4_behaviors())
      if (b.name == "reaching" || b.name == "pushing right") library.store(b);
    std::ofstream(options.scene)
        << R"({"table_z": -46, "objects": [{"name": "box",)"
        << R"( "position": [40, 25, -46], "size": [18, 18, 12], "color": "yellow"}]})";
  }
  Json get(const std::string& path, const std::map<std::string, std::string>& query = {}) const {
    const Reply r = dashboard_get(options, path, query);
    EXPECT_EQ(r.status, 200) << path << ": " << r.body;
    return Json::parse(r.body);
  }
};

TEST(Dashboard, TheApiShowsTheLibraryAndAGraphOfMatchingConditions) {
  const Files f;
  const Json library = f.get("/api/library");
  std::map<std::string, Json> by_name;
  for (const Json& b : library["behaviors"]) by_name[b["name"]] = b;
  ASSERT_TRUE(by_name.count("reaching") && by_name.count("pushing right"));
  const Json graph = f.get("/api/graph");
  ASSERT_FALSE(graph["edges"].empty());
  // An edge only where a post-result meets a pre-condition (0, unnecessary, accepts any).
  for (const Json& e : graph["edges"]) {
    const std::string from = e[0], to = e[1];
    if (by_name.count(from) && by_name.count(to) && to != "ending" && by_name[to]["pre"] != 0) {
      EXPECT_EQ(by_name[from]["post"], by_name[to]["pre"]) << from << " -> " << to;
    }
  }
  EXPECT_EQ(f.get("/api/status")["behaviors"], library["behaviors"].size());
}

// Experiment 3A's location 3: the right arm fails, the left pushes; both hand paths are there.
TEST(Dashboard, APlanCarriesTheRehearsalViewOfEachArm) {
  const Files f;
  const Json plan = f.get("/api/plan", {{"command", "push the box to the right"}});
  EXPECT_EQ(plan["decision"], "left");
  ASSERT_EQ(plan["attempts"].size(), 2u);
  for (const Json& a : plan["attempts"]) {
    const Json& path = plan["hand_paths"][a["arm"].get<std::string>()];
    ASSERT_GT(path.size(), 10u) << a;
    if (a.contains("via_point")) {
      EXPECT_LT(a["via_point"].get<std::size_t>(), path.size());
    }
  }
  EXPECT_EQ(plan["scene"]["objects"][0]["position"][1], 25);
  const Reply bad = dashboard_get(f.options, "/api/plan", {{"command", "sing me a song"}});
  EXPECT_EQ(bad.status, 400);
  EXPECT_FALSE(Json::parse(bad.body)["error"].get<std::string>().empty());
  EXPECT_EQ(dashboard_get(f.options, "/api/plan", {}).status, 400);
  EXPECT_EQ(dashboard_get(f.options, "/nothing", {}).status, 404);
  const Reply view = dashboard_get(f.options, "/api/view.png", {});
  EXPECT_EQ(view.type, "image/png");
  EXPECT_EQ(view.body.substr(1, 3), "PNG");
}

TEST(Dashboard, ServesThePageOverHttpOnLoopback) {
  const Files f;
  std::atomic<bool> stop{false};
  std::atomic<int> port{0};
  bool served = false;
  std::thread server([&] { served = serve_dashboard(f.options, "127.0.0.1", 0, &stop, &port); });
  for (int i = 0; i < 200 && port == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_NE(port, 0);
  httplib::Client client("127.0.0.1", port);
  auto page = client.Get("/");
  for (int i = 0; i < 50 && !page; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    page = client.Get("/");
  }
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("<svg id=\"irs\""), std::string::npos);
  const auto status = client.Get("/api/status");
  ASSERT_TRUE(status);
  EXPECT_EQ(Json::parse(status->body)["library"], f.options.library);
  stop = true;
  server.join();
  EXPECT_TRUE(served);
}

// The page's script in a real browser (Debian's chromium, headless): the DOM it builds from the API
// holds the library, the decision and the rehearsal view's paths.
TEST(Dashboard, ChromiumRendersTheLibraryThePlanAndTheRehearsalView) {
  const test::Served s;
  const Json r = test::browse(s.url("/"), "document.documentElement.outerHTML", "dashboard_dom");
  ASSERT_TRUE(r.contains("result")) << r;
  const std::string page = r["result"];
  EXPECT_NE(page.find("<td>pushing right</td>"), std::string::npos) << page.substr(0, 2000);
  EXPECT_NE(page.find("(decision: left)"), std::string::npos);
  EXPECT_NE(page.find("right arm: collision_object"), std::string::npos);
  EXPECT_NE(page.find("<polyline"), std::string::npos);  // the arms' hand paths in the top view
  EXPECT_NE(page.find("<canvas"), std::string::npos);    // the 3-D view's WebGL canvas
}

// The robot the 3-D view draws is the kinematics' own; the npm modules and the figures are served
// as files, nothing outside their folders.
TEST(Dashboard, ServesTheRobotTheModulesAndTheFigures) {
  const Files f;
  const Json robot = f.get("/api/robot");
  const RobotModel model = read_robot_model(default_robot_urdf());
  for (Arm arm : kArms) {
    const Json& a = robot["arms"][to_string(arm)];
    ASSERT_EQ(a["joints"].size(), static_cast<std::size_t>(model.arm(arm).dof));
    for (std::size_t i = 0; i < a["joints"].size(); ++i) {
      EXPECT_EQ(a["joints"][i], model.arm(arm).joints[i].name);
      EXPECT_DOUBLE_EQ(a["home"][i].get<double>(), model.arm(arm).home[i]);
    }
  }
  const Reply urdf = dashboard_get(f.options, "/api/robot.urdf", {});
  EXPECT_EQ(urdf.body, test::slurp(default_robot_urdf()));
  const Reply three = dashboard_get(f.options, "/modules/three/build/three.core.js", {});
  EXPECT_EQ(three.status, 200);
  EXPECT_NE(three.body.find("REVISION = '187'"), std::string::npos);
  EXPECT_EQ(dashboard_get(f.options, "/modules/three/package.json", {}).status, 404);
  EXPECT_EQ(dashboard_get(f.options, "/modules/../../../etc/passwd.js", {}).status, 404);
  // Figures: what the folder holds, byte for byte; nothing else.
  EXPECT_TRUE(f.get("/api/figures")["figures"].empty());
  Files g;
  g.options.figures = g.dir / "figures";
  std::filesystem::create_directories(g.options.figures);
  const Reply view = dashboard_get(g.options, "/api/view.png", {});
  std::ofstream(g.options.figures + "/fig98.png", std::ios::binary) << view.body;
  std::ofstream(g.options.figures + "/notes.txt") << "not a figure";
  EXPECT_EQ(g.get("/api/figures")["figures"], Json::array({"fig98.png"}));
  const Reply figure = dashboard_get(g.options, "/figures/fig98.png", {});
  EXPECT_EQ(figure.type, "image/png");
  EXPECT_EQ(figure.body, view.body);
  EXPECT_EQ(dashboard_get(g.options, "/figures/notes.txt", {}).status, 404);
  EXPECT_EQ(dashboard_get(g.options, "/figures/../lib.db", {}).status, 404);
}

// The graph of a library too large to draw keeps its nodes and counts its edges.
TEST(Dashboard, ALargeGraphIsCountedNotListed) {
  const Files f;
  const Json all = f.get("/api/graph");
  const Json few = f.get("/api/graph", {{"max_edges", "1"}});
  ASSERT_GT(all["edges"].size(), 1u);
  EXPECT_TRUE(few["truncated"].get<bool>());
  EXPECT_EQ(few["edge_count"], all["edges"].size());
  EXPECT_EQ(few["nodes"], all["nodes"]);
  EXPECT_FALSE(f.get("/api/graph", {{"max_edges", "100000"}}).contains("truncated"));
}

TEST(DashboardCli, ABadSceneIsExitStatusTwo) {
  const Files f;
  const test::CliRun r = test::run_cogil("serve --library " + f.options.library + " --scene " +
                                         (f.dir / "none.json") + " --port 0");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("none.json"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace cogil

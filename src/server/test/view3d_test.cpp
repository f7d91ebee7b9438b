// The dashboard in a real browser (Debian's chromium, headless, WebGL on SwiftShader), driven over
// the DevTools protocol (browser.mjs): the three.js scene graph holds the URDF's links, the
// scene's boxes where the scene says, each arm's rehearsal drawn joint by joint so that the
// URDF's tool link ends where the rehearsal's hand path ends, the failing via point and link
// marked, and a replayed MuJoCo execution ends with the box where physics left it. Screenshots
// go to the build folder (dashboard_*.png) to be looked at.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <set>
#include <vector>

#include "core/test/paths.h"
#include "memory/library.h"
#include "server/test/served.h"

namespace cogil {
namespace {

std::set<std::string> urdf_links(const std::string& urdf) {
  const std::string text = test::slurp(urdf);
  std::set<std::string> links;
  const std::regex link(R"re(<link\s+name="([^"]+)")re");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), link); it != std::sregex_iterator();
       ++it)
    links.insert((*it)[1]);
  return links;
}

double distance(const Json& a, const Json& b) {
  double sum = 0;
  for (int i = 0; i < 3; ++i) sum += std::pow(a[i].get<double>() - b[i].get<double>(), 2);
  return std::sqrt(sum);
}

// Each rehearsal clip at its end: the tool link's place, the hand path's last solved via point.
const std::string kClipEnds =
    "Object.fromEntries(Object.keys(cogilView.clips).filter(n => n.endsWith('rehearsal')).map(n => "
    "{ cogilView.select(n); const c = cogilView.clip; cogilView.seek(c.duration); "
    "const s = cogilView.state(); return [n, {arm: c.arm, verdict: c.attempt.verdict, "
    "via_point: c.attempt.via_point, link: c.attempt.link, solved: c.view.joint_path.length, "
    "hand_path: c.view.hand_path, tool_path: c.view.tool_path, tool: s.tools[c.arm], markers: "
    "s.markers, "
    "failed_links: s.failed_links, tools: s.tools, home_tools: Object.fromEntries("
    "Object.entries(cogilView.info.arms).map(([a, i]) => [a, i.home_tool]))}]; }))";

void expect_rehearsals_drawn(const Json& ends, const std::set<std::string>& links) {
  ASSERT_FALSE(ends.empty());
  for (const auto& [name, e] : ends.items()) {
    const int last = e["solved"].get<int>() - 1;
    ASSERT_GE(last, 0) << name;
    // three.js's forward kinematics of the URDF at the rehearsed angles puts the tool link where
    // cogil's own (eq 77) puts the tool point of that pose; near the via point where IK met it.
    EXPECT_LT(distance(e["tool"], e["tool_path"][last]), 0.1) << name << ": " << e["tool"];
    EXPECT_LT(distance(e["tool"], e["hand_path"][last]), 10.0) << name << ": " << e["tool"];
    ASSERT_EQ(e["home_tools"].size(), 2u) << e["home_tools"];
    for (const auto& [arm, home] : e["home_tools"].items())  // the idle arm waits at home
      if (arm != e["arm"]) {
        EXPECT_LT(distance(e["tools"][arm], home), 0.1) << name << " " << arm;
      }
    if (e["verdict"] == "ok") continue;
    bool marked = false;
    for (const Json& m : e["markers"])
      if (m["name"] == "failing via point")
        marked = distance(m["position"], e["hand_path"][e["via_point"].get<int>()]) < 0.01;
    EXPECT_TRUE(marked) << name << ": " << e["markers"];
    if (e.contains("link")) {
      ASSERT_FALSE(e["failed_links"].empty()) << name << " " << e["link"];
      for (const Json& l : e["failed_links"]) EXPECT_TRUE(links.count(l)) << l;
    }
  }
}

TEST(Dashboard3D, TheRobotTheSceneAndEachArmsRehearsal) {
  const test::Served s;
  const Json r = test::browse(s.url("/"),
                              "({state: cogilView.state(), ends: " + kClipEnds +
                                  ", timing: JSON.parse(document.getElementById('timing')."
                                  "textContent)})",
                              "dashboard_isac");
  if (r.contains("result"))
    std::printf("[ measure ] 4 behaviors, page milestones (ms from navigation): %s\n",
                r["result"]["timing"].dump().c_str());
  ASSERT_TRUE(r.contains("result")) << r;
  const Json& state = r["result"]["state"];
  const auto links = urdf_links(test::source_dir() + "/data/robot/isac.urdf");
  std::set<std::string> drawn(state["links"].begin(), state["links"].end());
  EXPECT_EQ(drawn, links);
  const Json scene = Json::parse(test::slurp(s.files.options.scene));
  int boxes = 0;
  for (const char* kind : {"objects", "obstacles"})
    for (const Json& b : scene[kind]) {
      const Json& shown = state["boxes"][b["name"].get<std::string>()];
      EXPECT_LT(distance(shown["position"], b["position"]), 0.01) << b;
      EXPECT_EQ(shown["size"], b["size"]);
      ++boxes;
    }
  EXPECT_EQ(state["boxes"].size(), static_cast<std::size_t>(boxes));
  const Json& ends = r["result"]["ends"];
  EXPECT_EQ(ends["right rehearsal"]["verdict"], "collision_object");  // location 3
  EXPECT_EQ(ends["left rehearsal"]["verdict"], "ok");
  expect_rehearsals_drawn(ends, links);
}

// Another robot's URDF, drawn the same way (links without a <visual> are drawn as bones).
TEST(Dashboard3D, AnyUrdfIsDrawn) {
  const std::string robot = test::source_dir() + "/data/robot/dual_ur5e.json";
  const test::Served s(test::Served::Library::reaching_and_pushing, robot);
  const Json r = test::browse(s.url("/"), "({state: cogilView.state(), ends: " + kClipEnds + "})",
                              "dashboard_ur5e");
  ASSERT_TRUE(r.contains("result")) << r;
  const auto links = urdf_links(test::source_dir() + "/data/robot/dual_ur5e.urdf");
  const Json& drawn = r["result"]["state"]["links"];
  EXPECT_EQ(std::set<std::string>(drawn.begin(), drawn.end()), links);
  expect_rehearsals_drawn(r["result"]["ends"], links);
}

TEST(Dashboard3D, AReplayedExecutionEndsWithTheBoxWherePhysicsLeftIt) {
  const test::Served s;
  const std::string evaluate =
      "(() => { const name = 'execution (MuJoCo)'; cogilView.select(name); cogilView.seek(0); "
      "const start = cogilView.state().boxes.box.position; const c = cogilView.clip; "
      "cogilView.seek(c.duration / 2); const middle = cogilView.state().boxes.box.position; "
      "cogilView.seek(c.duration); return {start, middle, end: "
      "cogilView.state().boxes.box.position, "
      "execution: c.doc.execution, graph: [...document.querySelectorAll('#graph "
      ".node.on')].length, "
      "arrows: document.querySelectorAll('#graph line[marker-end]').length}; })()";
  const Json r = test::browse(s.url("/?execute=1"), evaluate, "dashboard_execution");
  ASSERT_TRUE(r.contains("result")) << r;
  const Json& e = r["result"];
  const Json scene = Json::parse(test::slurp(s.files.options.scene));
  const Json& start = scene["objects"][0]["position"];
  EXPECT_LT(distance(e["start"], start), 0.01);
  Json moved = Json::array();
  for (int i = 0; i < 3; ++i)
    moved.push_back(start[i].get<double>() +
                    e["execution"]["target_displacement"][i].get<double>());
  EXPECT_LT(distance(e["end"], moved), 0.3) << e["end"] << " vs " << moved;
  EXPECT_GT(e["execution"]["displacement_along"].get<double>(), 5.0);
  EXPECT_GT(e["arrows"].get<int>(), 0);
  EXPECT_EQ(e["graph"], 4);  // starting -> reaching -> pushing right -> ending, highlighted
}

// A command with two goals: the "both rehearsal" clip moves both arms at once on the executor's
// clock, each ending where its rehearsed path ends, and the replayed execution ends with each
// goal's box where MuJoCo left it.
TEST(Dashboard3D, BothArmsRehearsedAndReplayedTogether) {
  const test::Served s;
  for (const Behavior& b : table4_behaviors())
    if (b.name == "pushing left") BehaviorLibrary(s.files.options.library).store(b);
  std::ofstream(s.files.options.scene)
      << R"({"table_z": -46, "objects": [)"
      << R"({"name": "box", "position": [45, -30, -46], "size": [18, 18, 12], "color": "yellow"},)"
      << R"({"name": "ball", "position": [45, 30, -46], "size": [10, 10, 10], "color": "red"}]})";
  const std::string evaluate =
      "(() => { const c = cogilView.clips['both rehearsal']; "
      "if (!c) return {clips: Object.keys(cogilView.clips)}; "
      "const tools = () => JSON.parse(JSON.stringify(cogilView.state().tools)); "
      "const boxes = () => JSON.parse(JSON.stringify(cogilView.state().boxes)); "
      "cogilView.select('both rehearsal'); cogilView.seek(c.duration / 2); const mid = tools(); "
      "cogilView.seek(c.duration); const end = tools(); "
      "cogilView.select('execution (MuJoCo)'); const x = cogilView.clip; cogilView.seek(0); "
      "const start = boxes(); cogilView.seek(x.duration); "
      "return {mid, end, views: c.views, start, finish: boxes(), execution: x.doc.execution, "
      "home: Object.fromEntries(Object.entries(cogilView.info.arms).map(([a, i]) => "
      "[a, i.home_tool]))}; })()";
  const Json r = test::browse(
      s.url("/?command=push%20the%20box%20to%20the%20right%20and%20push%20the%20ball%20to%20the%20"
            "left&execute=1"),
      evaluate, "dashboard_both");
  ASSERT_TRUE(r.contains("result")) << r;
  const Json& e = r["result"];
  ASSERT_TRUE(e.contains("views")) << e;
  ASSERT_EQ(e["views"].size(), 2u) << e["views"];
  for (const char* arm : {"right", "left"}) {
    const Json& v = e["views"][arm];
    ASSERT_FALSE(v["tool_path"].empty()) << arm;
    EXPECT_LT(distance(e["end"][arm], v["tool_path"].back()), 0.1) << arm;
    EXPECT_GT(distance(e["mid"][arm], e["home"][arm]), 2.0) << arm << ": both move at once";
  }
  ASSERT_EQ(e["execution"]["goals"].size(), 2u) << e["execution"];
  for (const Json& g : e["execution"]["goals"]) {
    const std::string name = g["target"];
    Json moved = Json::array();
    for (int i = 0; i < 3; ++i)
      moved.push_back(e["start"][name]["position"][i].get<double>() +
                      g["target_displacement"][i].get<double>());
    EXPECT_LT(distance(e["finish"][name]["position"], moved), 0.3) << name;
    EXPECT_GT(std::abs(g["displacement_along"].get<double>()), 3.0) << name;
  }
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

// A 1000-behavior library: the page answers and draws the chosen sequence (timings reported,
// not asserted). Ten plans from the ready page, since one frame may wait behind the browser's other
// processes on two cores; and the same browser's first WebGL context on a bare page, the floor
// under the time to interactive that no page of ours can go below.
TEST(Dashboard3D, AThousandBehaviorLibrary) {
  const test::Served s(test::Served::Library::large);
  const std::string evaluate =
      "(async () => { const first = JSON.parse(document.getElementById('timing').textContent); "
      "const plans = []; for (let i = 0; i < 10; ++i) { await plan(); "
      "plans.push(JSON.parse(document.getElementById('timing').textContent)); } "
      "return {first, plans, rows: "
      "document.querySelectorAll('#library tr').length, on: "
      "document.querySelectorAll('#graph .node.on').length, note: "
      "document.getElementById('graph-note').textContent, resources: "
      "performance.getEntriesByType('resource').map(e => [e.name.split('/').slice(3).join('/'), "
      "Math.round(e.startTime), Math.round(e.responseEnd)])}; })()";
  const Json r = test::browse(s.url("/"), evaluate, "dashboard_1000");
  ASSERT_TRUE(r.contains("result")) << r;
  const Json& e = r["result"];
  EXPECT_EQ(e["rows"], 1003);  // the header, starting, ending and 1000 behaviors
  EXPECT_EQ(e["on"], 4);       // starting -> reaching -> pushing right -> ending
  EXPECT_NE(e["note"].get<std::string>().find("1002 behaviors"), std::string::npos) << e["note"];
  ASSERT_EQ(e["plans"].size(), 10u);
  std::vector<double> drawn, script;
  for (const Json& p : e["plans"]) {
    drawn.push_back(p["plan_drawn_ms"].get<double>());
    script.push_back(p["plan_script_ms"].get<double>());
  }
  const Json bare = test::browse(
      "data:text/html,<body data-ready=1>",
      "(() => { const c = document.createElement('canvas'); const t = performance.now(); "
      "c.getContext('webgl2', {antialias: true, preserveDrawingBuffer: true}); "
      "return performance.now() - t; })()",
      "dashboard_bare");
  ASSERT_TRUE(bare.contains("result")) << bare;
  const Json& f = e["first"];
  std::printf(
      "[ measure ] 1000 behaviors: interactive %.0f ms, of it %.0f ms making the WebGL context "
      "(a bare page's first context in the same browser: %.0f ms); the first plan drawn %.1f ms "
      "after its answer (while the modules load); 10 plans from the ready page drawn after their "
      "answers in %.1f ms median, %.1f ms at most (the page's script %.1f ms median)\n",
      f["interactive_ms"].get<double>(),
      f["webgl_ms"].get<double>() - f["modules_ms"].get<double>(), bare["result"].get<double>(),
      f["plan_drawn_ms"].get<double>(), median(drawn), *std::max_element(drawn.begin(), drawn.end()),
      median(script));
  std::printf("[ measure ] page milestones (ms from navigation): %s\n", f.dump().c_str());
}

}  // namespace
}  // namespace cogil

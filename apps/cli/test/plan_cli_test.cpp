#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <tuple>

#include <nlohmann/json.hpp>

#include "core/test/cli_run.h"

namespace cogil::test {
namespace {

using nlohmann::json;

std::string scene_file(const TempDir& dir, const std::string& name, const std::string& body) {
  const std::string path = dir / name;
  write_file(path, body);
  return path;
}

TEST(PlanCli, SwitchesArmsAndExplains) {
  TempDir dir("plan_switch");
  const std::string db = table4_library(dir);
  const std::string scene = scene_file(
      dir, "s.json",
      R"({"table_z": -46, "objects": [{"name": "box", "position": [40, 50, -46], "size": [18, 18, 12], "color": "yellow"}], "obstacles": []})");
  const CliRun r = run_cogil("plan --library " + db + " --scene " + scene +
                             " --command \"push the box to the right\" --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["decision"], "left");
  ASSERT_EQ(j["attempts"].size(), 2u);
  EXPECT_EQ(j["attempts"][0]["arm"], "right");
  EXPECT_NE(j["attempts"][0]["verdict"], "ok");
  EXPECT_TRUE(j["attempts"][0].contains("via_point"));
  EXPECT_EQ(j["attempts"][1]["verdict"], "ok");
  EXPECT_EQ(j["sequence"], json::array({"starting", "reaching", "pushing right", "ending"}));
  ASSERT_EQ(j["trajectory"].size(), 2u);
  EXPECT_EQ(j["trajectory"][0]["behavior"], "reaching");
  EXPECT_EQ(j["trajectory"][0]["method"], "attractor");
  EXPECT_EQ(j["trajectory"][0]["arm"], "left");
  EXPECT_EQ(j["trajectory"][1]["points"][0].size(), 4u);
  EXPECT_FALSE(j["message"].get<std::string>().empty());
}

// Before an arm is given up for an obstacle in its way, the potential field and then the global
// planner (OMPL) are tried; "while avoiding obstacles" asks for the field from the start.
TEST(PlanCli, AvoidsObstaclesBeforeGivingUpAnArmAndNamesTheMethod) {
  TempDir dir("plan_avoid");
  const std::string db = table4_library(dir);
  const std::string box =
      R"({"name": "box", "position": [55, -25, -46], "size": [18, 18, 12], "color": "yellow"})";
  const std::string post = scene_file(
      dir, "post.json",
      R"({"table_z": -46, "objects": [)" + box +
          R"(], "obstacles": [{"name": "post", "position": [40, -20, -46], "size": [4, 4, 40], "color": "blue"}]})");
  const std::string far_post = scene_file(
      dir, "far_post.json",
      R"({"table_z": -46, "objects": [{"name": "box", "position": [62.5, -45, -46], "size": [18, 18, 12]}],
          "obstacles": [{"name": "post", "position": [39, -31, -46], "size": [7.5, 3.5, 44]}]})");
  const std::string block = scene_file(
      dir, "block.json",
      R"({"table_z": -46, "objects": [)" + box +
          R"(], "obstacles": [{"name": "block", "position": [38, -18, -46], "size": [12, 12, 18], "color": "blue"}]})");
  // The seeded planner's first way is the same however long it may search: 2 s, so that a
  // sanitizer build on a loaded machine finds it too (avoidance_test.cpp).
  auto plan = [&](const std::string& scene, const std::string& command) {
    const CliRun r = run_cogil("plan --library " + db + " --scene " + scene +
                               " --planning-budget 2 --json --command \"" + command + "\"");
    EXPECT_EQ(r.status, 0) << r.err;
    return json::parse(r.out);
  };
  const std::string right = "push the box to the right";
  for (const std::string& command : {right, right + " while avoiding obstacles"}) {
    const json j = plan(post, command);  // the reach hits the post: the field goes around it
    EXPECT_EQ(j["decision"], "right") << command;
    EXPECT_EQ(j["attempts"][0]["method"], "potential_field") << command;
    const json far = plan(far_post, command);  // the field is caught: the planner's way
    EXPECT_EQ(far["decision"], "right") << command;
    EXPECT_EQ(far["attempts"][0]["method"], "ompl") << command;
    EXPECT_EQ(far["trajectory"][0]["method"], "ompl") << command;
  }
  // Where the reach is clear, the sub-goal still changes the motion: the potential field.
  EXPECT_EQ(plan(block, right)["attempts"][0]["method"], "attractor");
  EXPECT_EQ(plan(block, right + " while avoiding obstacles")["attempts"][0]["method"],
            "potential_field");
  const CliRun zero = run_cogil("plan --library " + db + " --scene " + post +
                                " --json --command \"" + right + "\" --planning-budget 0");
  EXPECT_EQ(zero.status, 2);
  EXPECT_NE(zero.err.find("--planning-budget"), std::string::npos) << zero.err;
  EXPECT_TRUE(zero.out.empty());
}

TEST(PlanCli, LearnWhenTheBehaviorIsMissing) {
  TempDir dir("plan_learn");
  const std::string db = dir / "empty.db";
  const std::string scene = scene_file(
      dir, "s.json",
      R"({"table_z": -46, "objects": [{"name": "box", "position": [40, -40, -46], "size": [18, 18, 12]}]})");
  const CliRun r = run_cogil("plan --library " + db + " --scene " + scene +
                             " --command \"push the box to the right\" --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["decision"], "learn");
  EXPECT_EQ(j["missing"], json::array({"pushing right"}));
}

TEST(PlanCli, BadScenesExitTwoNamingTheField) {
  TempDir dir("plan_bad");
  const std::string db = table4_library(dir);
  struct Case {
    const char* body;
    const char* must_name;
  };
  const Case cases[] = {
      {R"({"table_z": -46, "objects": [{"name": "box", "position": [40, -40, -20], "size": [18, 18, 12]}]})",
       "objects[0].position[2]"},
      {R"({"table_z": -46, "objects": [{"name": "box", "position": [40, -40, -46], "size": [18, 18, 12]}],
           "obstacles": [{"name": "post", "position": [45, -40, -46], "size": [5, 5, 20]}]})",
       "overlap"},
      {R"({"table_z": -46, "objects": [{"name": "box", "position": [40, -40, -46], "size": [18, -18, 12]}]})",
       "objects[0].size[1]"},
      {R"({"table_z": -46, "objects": [{"name": "box", "position": [40, -40], "size": [18, 18, 12]}]})",
       "objects[0].position"},
      {R"({"objects": []})", "table_z"},
      {R"({"table_z": -46, "objects": [{"name": "ball", "position": [40, -40, -46], "size": [18, 18, 12]}]})",
       "'box'"},
      {R"({"table_z": -46, "objects": [)", "not valid JSON"},
  };
  int i = 0;
  for (const Case& c : cases) {
    const std::string scene = scene_file(dir, "bad" + std::to_string(i++) + ".json", c.body);
    const CliRun r = run_cogil("plan --library " + db + " --scene " + scene +
                               " --command \"push the box to the right\" --json");
    EXPECT_EQ(r.status, 2) << c.body << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_NE(r.err.find(c.must_name), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(scene), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

// The physics part of a 3A/3B summary: every rehearsed arm executed in MuJoCo (rejected arms
// forced); the rehearsal never approves a motion that touches the obstacle or hits the box early.
void expect_safe_rehearsal(const json& j, int& trials, int& agree) {
  const json& s = j["summary"];
  EXPECT_EQ(s["unsafe_approvals"].get<int>(), 0) << s["disagreements"].dump(1);
  EXPECT_EQ(s["disagreements"].size(),
            static_cast<std::size_t>(s["arm_trials"].get<int>() -
                                     s["rehearsal_physics_agree"].get<int>()));
  for (const json& d : s["disagreements"]) EXPECT_NE(d["verdict"], "ok") << d.dump();
  EXPECT_TRUE(j["rows"][0].contains("trials"));
  trials += s["arm_trials"].get<int>();
  agree += s["rehearsal_physics_agree"].get<int>();
}

// The experiments reproduce the dissertation's tables at the agreement the issue asks for, and
// the rehearsal agrees with physics on nearly every arm: measured 262 of 276 arm trials; the 14
// others are one geometric fact, the right arm missing the push start of a box at {40, 25} by
// 2.6 mm, which the rehearsal calls unreachable (as Tables 6 and 9 reject that arm) and physics
// forgives.
TEST(ExperimentCli, ThreeAAndThreeBAgreeWithTheDissertationAndWithPhysics) {
  TempDir dir("exp3");
  int trials = 0, agree = 0;
  CliRun r = run_cogil("experiment 3a --out " + (dir / "out") + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  json j = json::parse(r.out);
  ASSERT_EQ(j["rows"].size(), 10u);
  EXPECT_GE(j["summary"]["agree_with_table6"].get<int>(), 9);
  expect_safe_rehearsal(j, trials, agree);
  EXPECT_NE(slurp(dir / "out/3a.md").find("arm trials agree"), std::string::npos);
  EXPECT_FALSE(slurp(dir / "out/3a.csv").empty());
  r = run_cogil("experiment 3b --out " + (dir / "out") + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  j = json::parse(r.out);
  ASSERT_EQ(j["rows"].size(), 128u);
  EXPECT_GE(j["summary"]["feasibility_agrees_with_checked_outcome"].get<int>(), 109);  // 85 %
  EXPECT_EQ(j["rows"][0]["id"], "3B-1a-1");
  expect_safe_rehearsal(j, trials, agree);
  EXPECT_EQ(trials, 2 * (10 + 128));
  EXPECT_GE(agree, 262);
  // Tables 21 and 22: 8 locations of 16 cases, 4 obstacle sizes of 32, each beside the printed
  // rates; their feasible cases add up to the experiment's.
  int feasible = 0;
  for (const json& row : j["rows"]) feasible += row["decision"] != "refuse";
  for (const auto& [table, groups, cases] :
       {std::tuple{"3b_table21", 8, 16}, std::tuple{"3b_table22", 4, 32}}) {
    const json t = json::parse(slurp(dir / ("out/" + std::string(table) + ".json")));
    ASSERT_EQ(t["rows"].size(), static_cast<std::size_t>(groups)) << table;
    double feasible_cases = 0;
    for (const json& row : t["rows"]) {
      EXPECT_EQ(row["cases"], cases) << table;
      EXPECT_FALSE(row["dissertation feasibility"].get<std::string>().empty()) << table;
      feasible_cases += row["feasibility %"].get<double>() * cases / 100;
    }
    EXPECT_NEAR(feasible_cases, feasible, 1e-6) << table;
  }
  EXPECT_EQ(run_cogil("experiment 9z --out " + (dir / "out")).status, 2);
}

TEST(BenchCli, ReportsEveryStage) {
  const CliRun r = run_cogil("bench --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  for (const char* key :
       {"bsg_us", "bg_right_us", "bg_left_us", "irs_right_us", "irs_left_us", "plan_us"}) {
    ASSERT_TRUE(j.contains(key)) << key;
    EXPECT_GT(j[key].get<double>(), 0) << key;
  }
  EXPECT_GT(j.at("dmp_rollout_us").get<double>(), 0);
  EXPECT_GT(j.at("dmp_rollout_first_time_us").get<double>(), 0);
  // Each ratio is Table 24's average for the stage over ours (BGRA 11.6873 ms, IRSLA 0.7900 ms,
  // the plan against the row's sum 24.5251 ms).
  const json& ratio = j.at("ratio_to_dissertation");
  EXPECT_NEAR(ratio.at("bg_right").get<double>() * j.at("bg_right_us").get<double>(), 11687.3, 0.1);
  EXPECT_NEAR(ratio.at("irs_left").get<double>() * j.at("irs_left_us").get<double>(), 790.0, 0.01);
  EXPECT_NEAR(ratio.at("plan").get<double>() * j.at("plan_us").get<double>(), 24525.1, 0.1);
  EXPECT_NEAR(ratio.at("experiment_3b_all_cases").get<double>() *
                  j.at("experiment_3b_all_cases_ms").get<double>(),
              128 * 24.5251, 1e-3);
  EXPECT_GT(j.at("ratio_to_peer").at("dmp_rollout_vs_dmpbbo_rk4").get<double>(),
            j.at("ratio_to_peer").at("dmp_rollout_vs_dmpbbo_euler").get<double>());
  // Against the first time (dmpbbo integrates every time): 4.8 us was 16x its Euler loop.
  EXPECT_NEAR(j.at("ratio_to_peer").at("dmp_rollout_vs_dmpbbo_euler").get<double>() *
                  j.at("dmp_rollout_first_time_us").get<double>(),
              4.8 * 16, 1e-6);
}

}  // namespace
}  // namespace cogil::test

namespace cogil::test {
namespace {

TEST(ExecuteCli, PushMovesTheBoxInPhysicsAndAForcedArmRuns) {
  TempDir dir("execute");
  const std::string db = dir / "lib.db";
  run_cogil("library --library " + db + " --add reaching --pre 0 --internal 0 --post 1");
  run_cogil("library --library " + db + " --add \"pushing right\" --pre 1 --internal 0 --post 1");
  const std::string scene = dir / "s.json";
  write_file(
      scene,
      R"({"table_z": -46, "objects": [{"name": "box", "position": [40, -40, -46], "size": [18, 18, 12]}]})");
  CliRun r = run_cogil("execute --library " + db + " --scene " + scene +
                       " --command \"push the box to the right\" --json");
  ASSERT_EQ(r.status, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["decision"], "right");
  EXPECT_EQ(j["execution"]["arm"], "right");
  EXPECT_TRUE(j["execution"]["success"]);
  EXPECT_LT(j["execution"]["target_displacement"][1].get<double>(), -5.0);
  EXPECT_FALSE(j["execution"]["obstacle_contact"]);
  r = run_cogil("execute --library " + db + " --scene " + scene +
                " --command \"push the box to the right\" --arm left --json");
  ASSERT_EQ(r.status, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["decision"], "right");
  EXPECT_EQ(j["execution"]["arm"], "left");
  EXPECT_EQ(run_cogil("execute --library " + db + " --scene " + scene +
                      " --command \"push the box to the right\" --arm middle")
                .status,
            2);
}

// A scene whose boxes start inside one another cannot be simulated: exit 2 and one line naming
// both. (A non-finite via point or joint angle is refused by the executor: execution_test's
// Execute.RejectsBadInput.)
TEST(ExecuteCli, InterpenetratingSceneExitsTwoWithOneLine) {
  TempDir dir("execute_bad");
  const std::string db = table4_library(dir);
  for (
      const char* body :
      {R"({"table_z": -46, "objects": [{"name": "box", "position": [40, -40, -46], "size": [18, 18, 12]}],
            "obstacles": [{"name": "wall", "position": [45, -40, -46], "size": [5, 5, 20]}]})",
       R"({"table_z": -46, "objects": [{"name": "box", "position": [40, -40, -46], "size": [18, 18, 12]},
                                        {"name": "cup", "position": [45, -35, -46], "size": [5, 5, 5]}]})"}) {
    const std::string scene = scene_file(dir, "s.json", body);
    const CliRun r = run_cogil("execute --library " + db + " --scene " + scene +
                               " --command \"push the box to the right\" --json");
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_NE(r.err.find("interpenetrating"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  }
}

// Two goals joined by "and": both arms planned and run at once, each target reported; the same
// object twice, an unknown second object and a forced arm are bad input, with nothing written.
TEST(ExecuteCli, TwoGoalsRunBothArmsAtOnce) {
  TempDir dir("two_goals");
  const std::string db = table4_library(dir);
  run_cogil("library --library " + db + " --add \"pushing left\" --pre 1 --internal 0 --post 1");
  const std::string scene = scene_file(
      dir, "s.json",
      R"({"table_z": -46, "objects": [{"name": "box", "position": [45, -30, -46], "size": [18, 18, 12]},
                                       {"name": "ball", "position": [45, 30, -46], "size": [10, 10, 10]}]})");
  const std::string command =
      " --command \"push the box to the right and push the ball to the left\"";
  const std::string save = dir / "run.json";
  CliRun r = run_cogil("execute --library " + db + " --scene " + scene + command +
                       " --json --save " + save);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["decision"], "both");
  ASSERT_EQ(j["goals"].size(), 2u);
  EXPECT_NE(j["goals"][0]["arm"], j["goals"][1]["arm"]);
  std::set<std::string> arms;
  for (const auto& t : j["trajectory"]) arms.insert(t["arm"].get<std::string>());
  EXPECT_EQ(arms.size(), 2u);
  const json& e = j["execution"];
  EXPECT_EQ(e["arm"], "both");
  EXPECT_TRUE(e["success"]);
  EXPECT_FALSE(e["arm_contact"]);
  ASSERT_EQ(e["goals"].size(), 2u);
  EXPECT_EQ(e["goals"][0]["target"], "box");
  EXPECT_LT(e["goals"][0]["target_displacement"][1].get<double>(), -5.0);
  EXPECT_EQ(e["goals"][1]["target"], "ball");
  EXPECT_GT(e["goals"][1]["target_displacement"][1].get<double>(), 5.0);
  std::set<std::string> recorded;
  const json run = json::parse(slurp(save));
  for (const auto& s : run["trajectory"]) recorded.insert(s["arm"].get<std::string>());
  EXPECT_EQ(recorded.size(), 2u);

  for (const char* bad : {"push the box to the right and push the box to the left",
                          "push the box to the right and push the toy to the left"}) {
    const std::string out = dir / "bad.json";
    r = run_cogil("execute --library " + db + " --scene " + scene + " --command \"" + bad +
                  "\" --json --save " + out);
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << bad;
  }
  r = run_cogil("execute --library " + db + " --scene " + scene + command + " --arm left");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("two goals"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace cogil::test

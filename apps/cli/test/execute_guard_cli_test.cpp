// The execution guard of `cogil execute`: nothing runs that the rehearsal has not approved unless
// --arm forces it, and every run records whether it was forced and what the rehearsal said.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/test/cli_run.h"

namespace cogil::test {
namespace {

using nlohmann::json;

std::string box_at(const TempDir& dir, double x, double y) {
  const std::string scene = dir / "scene.json";
  write_file(scene, R"({"table_z": -46, "objects": [{"name": "box", "position": [)" +
                        std::to_string(x) + ", " + std::to_string(y) +
                        R"(, -46], "size": [18, 18, 12]}]})");
  return scene;
}

std::string verdict_of(const json& plan, const std::string& arm) {
  for (const json& a : plan["attempts"])
    if (a["arm"] == arm) return a["verdict"];
  return "";
}

const char* const kCommand = " --command \"push the box to the right\"";

// Experiment 3A's location 10 (70, 90) is out of both arms' working space: refused.
TEST(ExecuteGuard, ARefusedPlanIsNotExecutedAndNothingIsWritten) {
  TempDir dir("guard_refuse");
  const std::string db = table4_library(dir);
  const std::string scene = box_at(dir, 70, 90);
  const std::string save = dir / "run.json";
  const CliRun plan =
      run_cogil("plan --library " + db + " --scene " + scene + kCommand + " --json");
  ASSERT_EQ(plan.status, 0) << plan.err;
  ASSERT_EQ(json::parse(plan.out)["decision"], "refuse");
  const CliRun r = run_cogil("execute --library " + db + " --scene " + scene + kCommand +
                             " --json --save " + save);
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_NE(r.err.find(scene), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not executed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("out_of_workspace"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(save));
}

// Location 3 (40, 25): the rehearsal rejects the right arm and approves the left. The approved
// run is not forced; forcing either arm is recorded as forced, with the rehearsal's verdict.
TEST(ExecuteGuard, EveryForcedRunIsRecordedWithTheRehearsalsVerdict) {
  TempDir dir("guard_force");
  const std::string db = table4_library(dir);
  const std::string scene = box_at(dir, 40, 25);
  const std::string base = "execute --library " + db + " --scene " + scene + kCommand + " --json";
  CliRun r = run_cogil(base);
  ASSERT_EQ(r.status, 0) << r.err;
  json j = json::parse(r.out);
  ASSERT_EQ(j["decision"], "left");
  EXPECT_EQ(j["execution"]["forced"], false);
  EXPECT_EQ(j["execution"]["approved"], true);
  EXPECT_EQ(j["execution"]["rehearsal_verdict"], "ok");

  r = run_cogil(base + " --arm right");
  ASSERT_EQ(r.status, 0) << r.err;
  j = json::parse(r.out);
  const std::string rejected = verdict_of(j, "right");
  ASSERT_FALSE(rejected.empty());
  ASSERT_NE(rejected, "ok");
  EXPECT_EQ(j["execution"]["arm"], "right");
  EXPECT_EQ(j["execution"]["forced"], true);
  EXPECT_EQ(j["execution"]["approved"], false);
  EXPECT_EQ(j["execution"]["rehearsal_verdict"], rejected);

  r = run_cogil(base + " --arm left");
  ASSERT_EQ(r.status, 0) << r.err;
  j = json::parse(r.out);
  EXPECT_EQ(j["execution"]["forced"], true);
  EXPECT_EQ(j["execution"]["approved"], true);
  EXPECT_EQ(j["execution"]["rehearsal_verdict"], "ok");

  r = run_cogil("execute --library " + db + " --scene " + scene + kCommand + " --arm right");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("forced: the right arm ran, its rehearsal verdict " + rejected +
                       " (not approved)"),
            std::string::npos)
      << r.out;
}

// A refused plan forced onto an arm runs, recorded as forced and not approved.
TEST(ExecuteGuard, ARefusedPlanRunsOnlyWhenForced) {
  TempDir dir("guard_refuse_forced");
  const std::string db = table4_library(dir);
  const std::string scene = box_at(dir, 70, 90);
  const CliRun r =
      run_cogil("execute --library " + db + " --scene " + scene + kCommand + " --arm left --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["decision"], "refuse");
  EXPECT_EQ(j["execution"]["forced"], true);
  EXPECT_EQ(j["execution"]["approved"], false);
  EXPECT_EQ(j["execution"]["rehearsal_verdict"], verdict_of(j, "left"));
}

}  // namespace
}  // namespace cogil::test

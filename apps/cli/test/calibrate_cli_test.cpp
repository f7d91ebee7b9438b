#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "core/test/cli_run.h"

namespace cogil::test {
namespace {

using nlohmann::json;

json reach_end(const std::string& db, const std::string& scene) {
  const CliRun r = run_cogil("plan --library " + db + " --scene " + scene +
                             " --command \"push the box to the right\" --json");
  EXPECT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["decision"], "left");
  return j["trajectory"][0]["points"].back();
}

TEST(CalibrateCli, StoresTheMeasuredErrorAndPlanAppliesIt) {
  TempDir dir("calibrate");
  const std::string db = table4_library(dir);
  const std::string scene = dir / "s.json";
  write_file(
      scene,
      R"({"table_z": -46, "objects": [{"name": "box", "position": [40, 50, -46], "size": [18, 18, 12]}]})");
  const json before = reach_end(db, scene);

  CliRun r = run_cogil("calibrate --library " + db + " --body-error isac --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json cal = json::parse(r.out);
  ASSERT_EQ(cal["arms"].size(), 2u);
  for (const json& arm : cal["arms"]) {
    EXPECT_TRUE(arm["stored"]) << arm.dump();
    EXPECT_EQ(arm["threshold"], 12.0);
    EXPECT_GT(arm["magnitude"].get<double>(), 1.0);
    EXPECT_GE(arm["probes"].size(), 4u);
  }
  EXPECT_EQ(cal["arms"][0]["arm"], "right");
  const json error = cal["arms"][1]["error"];

  r = run_cogil("library --library " + db + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json lib = json::parse(r.out);
  ASSERT_EQ(lib["compensator"].size(), 2u);
  EXPECT_EQ(lib["compensator"][0]["arm"], "right");
  EXPECT_EQ(lib["compensator"][0]["error"], cal["arms"][0]["error"]);
  EXPECT_EQ(lib["compensator"][1]["error"], error);

  const json after = reach_end(db, scene);  // eq 30: the left arm's reaching goal moved
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(after[k].get<double>() - before[k].get<double>(), error[k].get<double>(), 1e-6);
}

// Experiment 3A's location 1 on the miscalibrated body: the push touches the box early without
// the compensator and succeeds once the arm is calibrated.
TEST(CalibrateCli, TheCalibratedMiscalibratedBodyPushesTheBox) {
  TempDir dir("calibrate_push");
  const std::string db = table4_library(dir);
  const std::string scene = dir / "s.json";
  write_file(
      scene,
      R"({"table_z": -46, "objects": [{"name": "box", "position": [40, -40, -46], "size": [18, 18, 12]}]})");
  const std::string execute = "execute --library " + db + " --scene " + scene +
                              " --command \"push the box to the right\" --body-error isac --json";
  CliRun r = run_cogil(execute);
  ASSERT_EQ(r.status, 0) << r.err;
  json j = json::parse(r.out);
  EXPECT_EQ(j["decision"], "right");
  EXPECT_FALSE(j["execution"]["success"]);
  EXPECT_TRUE(j["execution"]["early_target_contact"]);

  ASSERT_EQ(run_cogil("calibrate --library " + db + " --arm right --body-error isac").status, 0);
  r = run_cogil(execute);
  ASSERT_EQ(r.status, 0) << r.err;
  j = json::parse(r.out);
  EXPECT_EQ(j["decision"], "right");
  EXPECT_TRUE(j["execution"]["success"]) << j["execution"].dump();
  EXPECT_FALSE(j["execution"]["early_target_contact"]);
}

TEST(CalibrateCli, ACalibratedBodyMeasuresAlmostNothing) {
  TempDir dir("calibrate_none");
  const CliRun r = run_cogil("calibrate --library " + (dir / "lib.db") + " --arm left --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["arms"].size(), 1u);
  EXPECT_EQ(j["arms"][0]["arm"], "left");
  EXPECT_LT(j["arms"][0]["magnitude"].get<double>(), 0.5);
}

TEST(CalibrateCli, BadInputExitsTwoAndLeavesTheLibraryAsItWas) {
  TempDir dir("calibrate_bad");
  const std::string db = table4_library(dir);
  const std::string text = dir / "not_a_db.db";
  write_file(text, "plain text, not SQLite at all, long enough to be read as a header........\n");
  const std::string before = slurp(db), text_before = slurp(text);
  struct Case {
    std::string args, field, value;
  };
  const Case cases[] = {
      {"calibrate --library " + db + " --arm middle", "--arm", "middle"},
      {"calibrate --library " + db + " --body-error wobbly", "--body-error", "wobbly"},
      {"calibrate --library " + text, "not_a_db.db", ""},
  };
  for (const Case& c : cases) {
    const CliRun r = run_cogil(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(c.field), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.value), std::string::npos) << r.err;
  }
  EXPECT_EQ(slurp(db), before);
  EXPECT_EQ(slurp(text), text_before);
}

}  // namespace
}  // namespace cogil::test

// Experiments 1A, 1B and 2 in process, the teaching time, and `cogil experiment` on the binary.
#include "experiments/learning_experiments.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/test/cli_run.h"
#include "experiments/printed.h"
#include "robot/test/robot_test_util.h"

namespace cogil {
namespace {

TEST(LearningExperiments, OneAStoresTable27AndPlansThePushes) {
  const ExperimentReport t = experiment_1a(test::isac());
  EXPECT_EQ(t.summary["features_agree_with_table27"], t.summary["sets"]);
  EXPECT_EQ(t.summary["pushes"], 8);
  EXPECT_GE(t.summary["pushes_planned"].get<int>(), 6);  // the seed: location 4 is at the edge
  for (const Json& row : t.rows) {
    if (row["part"] != "generalization") continue;
    // Fig 53-56: the end (and for pushes the start) at the target dominates every other score.
    const auto& post = row["scores"]["post"];
    EXPECT_GT(post[0].get<double>(), 0.8) << row["set"];
    EXPECT_LT(row["scores"]["internal"][0].get<double>(), 0.5) << row["set"];
  }
  EXPECT_NE(to_markdown(t).find("| reaching, left arm |"), std::string::npos);
  EXPECT_NE(to_csv(t.table("1a_generation")).find("push the box to the"), std::string::npos);
}

// Table 15: the planned pushes executed on 1C's miscalibrated body without the compensator. As in
// the seed none fails, the reach misses by a few cm (under the 12 cm threshold) and the pushes
// follow the demonstrated ones within a few cm of DTW distance.
TEST(LearningExperiments, OneAExecutesItsPushesAsTable15) {
  const ExperimentReport t = experiment_1a(test::isac());
  const Json& table15 = t.summary["table15"];
  ASSERT_EQ(table15["pushes"].size(), t.summary["pushes_planned"].get<std::size_t>());
  for (const Json& p : table15["pushes"]) {
    EXPECT_TRUE(p["success"].get<bool>()) << p.dump();
    EXPECT_FALSE(p["early_target_contact"].get<bool>()) << p.dump();
    EXPECT_GT(p["reaching"].get<double>(), 0.5) << p.dump();  // the body's error shows
    EXPECT_LT(p["reaching"].get<double>(), 12.0) << p.dump();
    EXPECT_LT(p["pushing_dtw"].get<double>(), 8.0) << p.dump();
  }
  const Json& average = table15["average"];
  EXPECT_GT(average["pushing_dtw"].get<double>(), 0.0);
  EXPECT_LT(average["overall_box"].get<double>(), 12.0);
  EXPECT_NE(to_markdown(t).find("| 1-R4 |"), std::string::npos);
}

TEST(LearningExperiments, OneBFitsTheGaussianOfSuccessfulPushPoints) {
  const ExperimentReport t = experiment_1b(test::isac());
  const Json& s = t.summary;
  EXPECT_GT(s["successes"].get<int>(), 5);
  EXPECT_GT(s["failures"].get<int>(), 5);
  // Fig 63: the points that work are in the middle and low on the face.
  EXPECT_LT(std::abs(s["offset_from_centre"][0].get<double>()), 1.0);
  EXPECT_LT(s["offset_from_centre"][2].get<double>(), -0.5);
  EXPECT_GT(s["offset_from_centre"][2].get<double>(), -5.0);
  const auto& cov = s["covariance"];
  EXPECT_NEAR(cov[0][2].get<double>(), cov[2][0].get<double>(), 1e-12);
  EXPECT_GT(cov[0][0].get<double>(), 0);
  EXPECT_TRUE(s["decision"] == "right" || s["decision"] == "left") << s["decision"];
}

TEST(LearningExperiments, TwoFindsTheYoyoSequenceAndReproducesTheMotion) {
  const ExperimentReport t = experiment_2(test::isac());
  const Json& s = t.summary;
  EXPECT_EQ(s["recognised"], 2);
  EXPECT_EQ(s["known_segments"], 2);
  EXPECT_EQ(s["yoyo_features"], (Json{{"pre", 3}, {"internal", 1}, {"post", 3}}));
  EXPECT_EQ(s["cyclic_features"], (Json{{"pre", 3}, {"internal", 1}, {"post", 3}}));
  EXPECT_EQ(s["cycles"], 5);
  EXPECT_EQ(s["sequence"], (Json{"starting", "reaching", "grasping", "yo-yo motion", "ending"}));
  EXPECT_EQ(s["similar"], s["generated"]);  // Table 17's criterion: every ratio below 2 %
  EXPECT_LT(s["worst_ratio"].get<double>(), printed().table17_criterion);
  // Table 18: the five throws of one demonstration differ by their timing and the camera's
  // jitter (0.7 cm RMS of a 40 cm cycle) more than the dissertation's 0.02-0.18 %.
  EXPECT_GE(s["cyclic_similar"].get<int>(), 2);
  int executed = 0;
  for (const Json& row : t.rows) {
    if (row["part"] == "table18") {
      EXPECT_LT(row["ratio"].get<double>(), 2 * printed().table17_criterion);
    }
    if (row["part"] == "generation" && row.contains("execution")) {  // on the MuJoCo body
      const Json& e = row["execution"];
      EXPECT_TRUE(e["success"].get<bool>()) << row["position"];
      EXPECT_TRUE(e["grasped"].get<bool>()) << row["position"];
      // The toy goes up with the hand: the learned yo-yo motion ends higher than it starts.
      EXPECT_GT(e["target_displacement"][2].get<double>(), 10.0) << row["position"];
      ++executed;
    }
  }
  EXPECT_EQ(executed, 3);
}

// Teaching the same 16 demonstrations twice gives the same behavior (its speed is measured by
// `cogil bench`, key teach_16_reaching_ms, not here).
TEST(LearningExperiments, TeachingSixteenDemonstrationsIsRepeatable) {
  const std::vector<DemoSet> sets = read_demo_sets(data_path("demos"));
  const std::vector<DemonstrationFile> files = set_files(bundled_set(sets, "reaching"));
  ASSERT_EQ(files.size(), 16u);
  const Lesson first = learn_behavior("reaching", files, {});
  const Lesson second = learn_behavior("reaching", files, {});
  EXPECT_EQ(first.features, table1(0, 0, 1));
  EXPECT_EQ(second.features, first.features);
}

TEST(LearningExperimentsCli, WritesTablesForOneAOneBAndTwo) {
  test::TempDir dir("exp_learning");
  for (const char* id : {"1a", "1b", "2"}) {
    const test::CliRun r =
        test::run_cogil(std::string("experiment ") + id + " --out " + (dir / "out") + " --json");
    ASSERT_EQ(r.status, 0) << id << ": " << r.err;
    const Json j = Json::parse(r.out);
    EXPECT_EQ(j["experiment"], id);
    EXPECT_FALSE(j["rows"].empty());
    EXPECT_FALSE(test::slurp(dir / ("out/" + std::string(id) + ".md")).empty());
    EXPECT_FALSE(test::slurp(dir / ("out/" + std::string(id) + ".csv")).empty());
  }
  // Table 15 has a CSV of its own: a line per executed push, the averages, the dissertation's.
  const std::string table15 = test::slurp(dir / "out/1a_table15.csv");
  EXPECT_EQ(std::count(table15.begin(), table15.end(), '\n'), 1 + 8 + 2) << table15;
  EXPECT_NE(table15.find("\n1-R4,1,"), std::string::npos) << table15;
}

}  // namespace
}  // namespace cogil

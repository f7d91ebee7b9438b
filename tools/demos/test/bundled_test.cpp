// The bundled sets of data/demos (written by learning_make_demos) against Table 27 and
// Chapter IV.
#include <gtest/gtest.h>

#include <cstdlib>
#include <map>

#include "core/test/paths.h"
#include "learning/cycles.h"
#include "learning/segmentation.h"
#include "tools/demos/bundled_sets.h"

namespace cogil {
namespace {

std::string demos_dir() {
  const char* data = std::getenv("COGIL_DATA");
  return std::string(data ? data : test::source_dir() + "/data") + "/demos";
}

class Bundled : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    for (DemoSet& set : read_demo_sets(demos_dir())) sets_[set.name] = std::move(set);
  }
  static const DemoSet& set(const std::string& name) {
    const auto it = sets_.find(name);
    if (it == sets_.end()) throw std::runtime_error("no bundled set " + name);
    return it->second;
  }
  static std::map<std::string, DemoSet> sets_;
};
std::map<std::string, DemoSet> Bundled::sets_;

TEST_F(Bundled, Table27BasicBehaviors) {
  const std::map<std::string, Features> expected = {{"reaching", table1(0, 0, 1)},
                                                    {"reaching_coaching", table1(0, 0, 1)},
                                                    {"pushing_left", table1(1, 0, 1)},
                                                    {"pushing_right", table1(1, 0, 1)},
                                                    {"pushing_left_coaching", table1(1, 0, 1)},
                                                    {"pushing_right_coaching", table1(1, 0, 1)},
                                                    {"grasping", table1(1, 0, 3)},
                                                    {"releasing", table1(3, 0, 4)},
                                                    {"lifting", table1(3, 0, 3)}};
  for (const auto& [name, features] : expected) {
    EXPECT_EQ(set(name).expected, features) << name;
    EXPECT_EQ(generalize(score(set(name).demonstrations)), features) << name;
  }
}

TEST_F(Bundled, ReachingPerArmAsFigs53And54) {
  std::vector<Demonstration> left, right;
  for (const Demonstration& d : set("reaching").demonstrations)
    (d.arm == Arm::left ? left : right).push_back(d);
  ASSERT_EQ(left.size(), 8u);
  ASSERT_EQ(right.size(), 8u);
  for (const auto* demos : {&left, &right}) {
    const FeatureScores s = score(*demos);
    EXPECT_LT(s.internal[0], 0.3);  // scattered starts, two styles: no common dynamics
    EXPECT_EQ(generalize(s), table1(0, 0, 1));
  }
}

TEST_F(Bundled, YoyoPlayingSegmentsIntoReachingGraspingAndANewBehavior) {
  const std::vector<KnownBehavior> known = {{"reaching", table1(0, 0, 1)},
                                            {"grasping", table1(1, 0, 3)}};
  const std::vector<SegmentGroup> groups =
      recognize(set("yoyo_playing").demonstrations, known).value();
  ASSERT_EQ(groups.size(), 3u);
  EXPECT_EQ(groups[0].matches, std::vector<std::string>{"reaching"});
  EXPECT_EQ(groups[1].matches, std::vector<std::string>{"grasping"});
  EXPECT_TRUE(groups[2].matches.empty());
  EXPECT_GT(groups[2].scores.internal[0], 0.7);  // a repeated yo-yo motion: high
  EXPECT_EQ(groups[2].features, set("yoyo_playing").expected);
  EXPECT_EQ(groups[2].features, table1(3, 1, 3));
}

TEST_F(Bundled, CyclicYoyoSplitsIntoFiveSimilarCycles) {
  const std::vector<Cycle> cycles = split_cycles(set("yoyo_cyclic").demonstrations.at(0)).value();
  ASSERT_EQ(cycles.size(), 5u);
  std::vector<Demonstration> demos;
  for (const Cycle& c : cycles) demos.push_back(c.demonstration);
  const FeatureScores s = score(demos);
  EXPECT_GT(s.internal[0], s.internal[1]);  // similar dynamics rather than the same trajectory
  EXPECT_EQ(generalize(s), table1(3, 1, 3));
}

TEST_F(Bundled, FilesAreWhatTheGeneratorWrites) {
  // Stale data check: regenerating gives the same samples (to the files' 0.01 cm rounding).
  for (const DemoSet& fresh : bundled_demo_sets()) {
    const DemoSet& stored = set(fresh.name);
    ASSERT_EQ(stored.demonstrations.size(), fresh.demonstrations.size()) << fresh.name;
    for (std::size_t i = 0; i < fresh.demonstrations.size(); ++i) {
      const auto& a = stored.demonstrations[i].samples;
      const auto& b = fresh.demonstrations[i].samples;
      ASSERT_EQ(a.size(), b.size()) << fresh.name << " " << i;
      for (std::size_t k = 0; k < a.size(); ++k)
        ASSERT_LT((a[k].hand - b[k].hand).cwiseAbs().maxCoeff(), 0.011) << fresh.name << " " << i;
    }
  }
}

}  // namespace
}  // namespace cogil

#include "learning/features.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "core/error.h"
#include "learning/test/hand_made.h"

namespace cogil {
namespace {

using test::HandMade;
using test::table_box;

Features features_of(const std::vector<Demonstration>& demos) {
  return generalize(score(demos));
}

// Reaching the top of the box from starts scattered around the body (Fig 42), straight paths.
std::vector<Demonstration> scattered_reaches() {
  const Box box = table_box(42, -12);
  std::vector<Demonstration> demos;
  const Vec3 starts[] = {{10, -40, -10}, {20, -55, 0}, {5, -25, -30}, {25, -35, 5}, {0, -50, -20}};
  std::uint64_t seed = 1;
  for (const Vec3& s : starts)
    demos.push_back(
        HandMade(s, 0.3, seed++).hold(0.2).move_to(Vec3(42, -12, -31), 1.5).hold(0.3).done(box));
  return demos;
}

// The same yo-yo throws at five places, the yo-yo in hand (a 6 cm box around the hand).
std::vector<Demonstration> repeated_yoyo() {
  std::vector<Demonstration> demos;
  std::uint64_t seed = 10;
  for (double y : {-30.0, -22.0, -35.0, -15.0, -27.0}) {
    const Vec3 top(40, y, -15);
    const Box yoyo{"yo-yo", top - Vec3(0, 0, 3), Vec3(6, 4, 6), ""};
    HandMade h(top, 0.3, seed++, 1);
    h.hold(0.2).throw_down(20, 0.9).throw_down(19, 1.0).hold(0.2);
    const Vec3 end = h.done(yoyo).samples.back().hand - Vec3(0, 0, 3);
    demos.push_back(h.done(yoyo, end));
  }
  return demos;
}

TEST(Generalize, ScatteredReachingIsMinimizeDistanceAtTheEndOnly) {
  const FeatureScores s = score(scattered_reaches());
  EXPECT_LT(s.internal[0], 0.2);  // straight reaches: no dynamics of their own
  EXPECT_LT(s.internal[1], 0.2);  // and no common path
  EXPECT_EQ(generalize(s), table1(0, 0, 1));
}

TEST(Generalize, RepeatedYoyoKeepsSimilarDynamics) {
  const FeatureScores s = score(repeated_yoyo());
  EXPECT_GT(s.internal[0], 0.8);
  EXPECT_LT(s.internal[1], 0.5);  // five places: not the same trajectory
  EXPECT_EQ(generalize(s), table1(3, 1, 3));
}

TEST(Generalize, PushingMinimizesDistanceAtBothEnds) {
  std::vector<Demonstration> demos;
  for (double x : {40.0, 45.0, 50.0}) {
    const Box box = table_box(x, -10);
    const Vec3 contact(x, -10 - 9 - 2.5, -40);
    demos.push_back(HandMade(contact, 0.2, static_cast<std::uint64_t>(x))
                        .hold(0.3)
                        .move_to(contact + Vec3(0, 20, 0), 1.2)
                        .hold(0.3)
                        .done(box, box.position + Vec3(0, 20, 0)));
  }
  EXPECT_EQ(features_of(demos), table1(1, 0, 1));
}

TEST(Generalize, GraspingAndReleasing) {
  std::vector<Demonstration> grasps, releases;
  for (double y : {-30.0, -20.0, -10.0}) {
    const Box yoyo{"yo-yo", Vec3(40, y, -46), Vec3(6, 4, 6), ""};
    const Vec3 g = yoyo.centre();
    grasps.push_back(
        HandMade(g + Vec3(0, 0, 5)).move_to(g, 0.6).hold(0.3).grip(1).hold(0.5).done(yoyo));
    releases.push_back(HandMade(g, 0, 1, 1)
                           .hold(0.4)
                           .grip(0)
                           .hold(0.3)
                           .move_to(g + Vec3(0, 0, 12), 0.7)
                           .done(yoyo));
  }
  EXPECT_EQ(features_of(grasps), table1(1, 0, 3));
  EXPECT_EQ(features_of(releases), table1(3, 0, 4));
}

TEST(Generalize, AConsistentStandoffKeepsTheDistance) {
  // Hovering 15 cm above the object, whatever the object's place: "keep the distance".
  std::vector<Demonstration> demos;
  for (double y : {-30.0, -15.0, 0.0, 10.0}) {
    const Box box = table_box(45, y);
    const Vec3 above(45, y, -46 + 12 + 15);
    demos.push_back(
        HandMade(above, 0.3, 7).hold(0.3).move_to(above + Vec3(0, 8, 0), 1.0).done(box));
  }
  const FeatureScores s = score(demos);
  EXPECT_GT(s.pre[1], 0.8);
  EXPECT_EQ(to_int(generalize(s).pre), 2);
  EXPECT_EQ(to_int(generalize(s).post), 2);
}

TEST(Generalize, ObstacleAvoidedByADetour) {
  std::vector<Demonstration> demos;
  // Up and over an obstacle standing between the start and the box.
  const double starts[][2] = {{15, -35}, {30, -25}, {5, -30}};  // y, z
  for (int i = 0; i < 3; ++i) {
    const double x = 35 + 5 * i;
    const Box box = table_box(x, -40);
    HandMade h(Vec3(x - 5, starts[i][0], starts[i][1]), 0.2, static_cast<std::uint64_t>(i));
    h.hold(0.2).move_to(Vec3(x - 5, -5, -10), 0.7).move_to(Vec3(x - 5, -20, -10), 0.5);
    h.move_to(Vec3(x - 5, -40 + 9 + 3, -38), 0.7);
    Demonstration d = h.done(box);
    d.obstacles.push_back(Box{"obstacle", Vec3(x - 5, -12, -46), Vec3(5, 5, 25), "blue"});
    demos.push_back(d);
  }
  const FeatureScores s = score(demos);
  EXPECT_EQ(s.internal[2], 1.0);
  EXPECT_EQ(generalize(s), table1(0, 3, 1));
  // The same set without the obstacle in the record: no clearance to keep.
  for (Demonstration& d : demos) d.obstacles.clear();
  EXPECT_EQ(score(demos).internal[2], 0.0);
}

TEST(Generalize, TheSamePathRepeatedIsTheSameTrajectory) {
  std::vector<Demonstration> demos;
  const Box box = table_box(42, -12);
  for (std::uint64_t seed : {1u, 2u, 3u, 4u})
    demos.push_back(HandMade(Vec3(15, -40, -15), 0.3, seed)
                        .hold(0.2)
                        .move_to(Vec3(42, -12, -31), 1.4)
                        .hold(0.2)
                        .done(box));
  const FeatureScores s = score(demos);
  EXPECT_GT(s.internal[1], 0.8);
  EXPECT_EQ(generalize(s), table1(0, 2, 1));
}

TEST(Generalize, ScoresAreInvariantToTheOrderOfDemonstrations) {
  for (auto demos : {scattered_reaches(), repeated_yoyo()}) {
    const FeatureScores reference = score(demos);
    std::mt19937_64 rng(42);
    for (int trial = 0; trial < 5; ++trial) {
      std::shuffle(demos.begin(), demos.end(), rng);
      const FeatureScores s = score(demos);
      EXPECT_EQ(s.pre, reference.pre);
      EXPECT_EQ(s.internal, reference.internal);
      EXPECT_EQ(s.post, reference.post);
      EXPECT_EQ(generalize(s), generalize(reference));
    }
  }
}

TEST(Generalize, OneDemonstrationShowsNoSharedShape) {
  const FeatureScores s = score({repeated_yoyo()[0]});
  EXPECT_EQ(s.internal[0], 0.0);
  EXPECT_EQ(s.internal[1], 0.0);
  EXPECT_LT(s.pre[1], 0.01);
  EXPECT_EQ(generalize(s), table1(3, 0, 3));
}

TEST(Generalize, EmptySetIsAnInputError) {
  EXPECT_THROW(score({}), InputError);
}

TEST(Generalize, ArgmaxThresholdAndTies) {
  FeatureScores s;
  s.pre = {0.49, 0.3, 0, 0};
  s.internal = {0.6, 0.7, 0.1};
  s.post = {0.95, 0, 1.0, 0};
  EXPECT_EQ(generalize(s), table1(0, 2, 3));
  s.post = {1.0, 0, 1.0, 0};  // tie: the more specific feature 3 (object in hand)
  EXPECT_EQ(to_int(generalize(s).post), 3);
  EXPECT_EQ(to_int(generalize(s, 0.4).pre), 1);
  EXPECT_EQ(generalize(s, 0.75).internal, InternalConstraint::unnecessary);
}

TEST(DistanceToBox, ZeroInsideEuclideanOutside) {
  const Vec3 position(0, 0, -46), size(18, 18, 12);
  EXPECT_EQ(distance_to_box(Vec3(0, 0, -40), position, size), 0.0);
  EXPECT_DOUBLE_EQ(distance_to_box(Vec3(0, 0, -30), position, size), 4.0);    // above the top
  EXPECT_DOUBLE_EQ(distance_to_box(Vec3(0, -12, -40), position, size), 3.0);  // beside
  EXPECT_DOUBLE_EQ(distance_to_box(Vec3(12, 13, -40), position, size), 5.0);  // by an edge
}

}  // namespace
}  // namespace cogil

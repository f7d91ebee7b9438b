#include "learning/segmentation.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "learning/test/hand_made.h"

namespace cogil {
namespace {

using test::HandMade;

const Box kYoyo{"yo-yo", Vec3(40, -25, -46), Vec3(6, 4, 6), ""};

// Experiment 2's sequence by hand: rest, reach, pause, close, pause, lift, two throws.
HandMade yoyo_playing(const Vec3& start, std::uint64_t seed, const Box& yoyo = kYoyo) {
  const Vec3 g = yoyo.centre();
  HandMade h(start, 0.3, seed);
  h.hold(0.3).move_to(g, 1.5).hold(0.5).grip(1).hold(0.4);
  h.move_to(g + Vec3(0, 0, 24), 0.7).throw_down(20, 0.9).throw_down(20, 0.9);
  return h;
}

std::size_t first_grip_change(const Demonstration& d) {
  for (std::size_t i = 1; i < d.samples.size(); ++i)
    if (d.samples[i].grip != d.samples[i - 1].grip) return i;
  return 0;
}

TEST(Segmentation, GripperEventInARestMakesItsOwnSegment) {
  const Demonstration d = yoyo_playing(Vec3(10, -45, -15), 1).done(kYoyo);
  const std::vector<std::size_t> b = segment_boundaries(d);
  ASSERT_EQ(b.size(), 4u) << "reaching | grasping | yo-yo motion";
  EXPECT_EQ(b.front(), 0u);
  EXPECT_EQ(b.back(), d.samples.size() - 1);
  // The hand arrives at 0.3 + 1.5 s, closes at 2.3 s and leaves at 2.7 s; the rest around the
  // event is the grasping segment (its edges blur by the speed threshold's share of the move).
  const std::size_t event = first_grip_change(d);
  EXPECT_LT(b[1], event);
  EXPECT_GT(b[2], event);
  EXPECT_NEAR(d.samples[b[1]].t, 1.8, 0.25);
  EXPECT_NEAR(d.samples[b[2]].t, 2.7, 0.2);
}

TEST(Segmentation, TwoGripperEventsAndACarry) {
  // Grasp, carry 20 cm to the left, release, withdraw: five segments.
  const Vec3 g = kYoyo.centre();
  HandMade h(g + Vec3(-10, -10, 15), 0.2, 3);
  h.hold(0.3).move_to(g, 1.0).hold(0.4).grip(1).hold(0.4);
  h.move_to(g + Vec3(0, 20, 0), 1.2).hold(0.4).grip(0).hold(0.4).move_to(g + Vec3(0, 20, 15), 0.8);
  const Demonstration d = h.done(kYoyo, kYoyo.position + Vec3(0, 20, 0));
  const std::vector<Segment> segments = segment(d);
  ASSERT_EQ(segments.size(), 5u);
  // The carried object: it starts in the carry segment where it was grasped and ends 20 cm left.
  const Demonstration& carry = segments[2].demonstration;
  EXPECT_LT((carry.target.start - kYoyo.position).norm(), 1.5);
  EXPECT_LT((carry.target.end - (kYoyo.position + Vec3(0, 20, 0))).norm(), 1.5);
  EXPECT_EQ(generalize(score({segments[1].demonstration})), table1(1, 0, 3));
  EXPECT_EQ(generalize(score({segments[3].demonstration})), table1(3, 0, 4));
  EXPECT_EQ(to_int(generalize(score({segments[2].demonstration})).pre), 3);  // object in hand
}

TEST(Segmentation, ARestWithoutGripperEventSplitsAtItsSpeedMinimum) {
  // Reach the box's side, pause, push it 20 cm left: two segments, split inside the pause.
  const Box box = test::table_box(45, -20);
  HandMade h(Vec3(10, -45, -15), 0.2, 5);
  h.hold(0.3).move_to(Vec3(45, -31.5, -40), 1.4).hold(0.6).move_to(Vec3(45, -11.5, -40), 1.2);
  const Demonstration d = h.done(box, box.position + Vec3(0, 20, 0));
  const std::vector<Segment> segments = segment(d);
  ASSERT_EQ(segments.size(), 2u);
  EXPECT_GT(d.samples[segments[0].end].t, 1.7);
  EXPECT_LT(d.samples[segments[0].end].t, 2.3);
  EXPECT_EQ(generalize(score({segments[0].demonstration})), table1(0, 0, 1));  // reaching
  EXPECT_EQ(generalize(score({segments[1].demonstration})), table1(1, 0, 1));  // pushing
}

TEST(Segmentation, YoyoThrowsAreNotSplit) {
  const Vec3 top(40, -25, -15);
  HandMade h(top, 0.3, 9, 1);
  h.hold(0.2);
  for (int i = 0; i < 4; ++i) h.throw_down(20, 0.9);
  EXPECT_EQ(segment_boundaries(h.done(kYoyo)).size(), 2u);
}

TEST(Segmentation, RecognizesKnownBehaviorsAcrossDemonstrations) {
  // Experiment 2: the yo-yo at several places, the teacher starting from several places.
  std::vector<Demonstration> sequences;
  const Vec3 starts[] = {{10, -45, -15}, {20, -55, 0}, {0, -30, -30}, {25, -50, -5}};
  const double ys[] = {-25, -35, -15, -30};
  for (std::size_t i = 0; i < 4; ++i) {
    const Box yoyo{"yo-yo", Vec3(40, ys[i], -46), kYoyo.size, ""};
    const HandMade h = yoyo_playing(starts[i], 20 + i, yoyo);
    const Demonstration whole = h.done(yoyo);
    // The yo-yo ends in hand, as far below the hand's centre as when it was grasped.
    sequences.push_back(h.done(yoyo, whole.samples.back().hand - (yoyo.centre() - yoyo.position)));
  }
  const std::vector<KnownBehavior> known = {{"reaching", table1(0, 0, 1)},
                                            {"grasping", table1(1, 0, 3)},
                                            {"pushing left", table1(1, 0, 1)}};
  const std::vector<SegmentGroup> groups = recognize(sequences, known).value();
  ASSERT_EQ(groups.size(), 3u);
  EXPECT_EQ(groups[0].features, table1(0, 0, 1));
  EXPECT_EQ(groups[0].matches, std::vector<std::string>{"reaching"});
  EXPECT_EQ(groups[1].matches, std::vector<std::string>{"grasping"});
  EXPECT_TRUE(groups[2].matches.empty());  // the new behavior to learn
  EXPECT_EQ(groups[2].features, table1(3, 1, 3));
  EXPECT_EQ(groups[2].instances.size(), 4u);
}

TEST(Segmentation, DifferentSequencesAreAnInputError) {
  const Demonstration a = yoyo_playing(Vec3(10, -45, -15), 1).done(kYoyo);
  const Demonstration b = HandMade(Vec3(10, -45, -15)).move_to(kYoyo.centre(), 1.5).done(kYoyo);
  EXPECT_FALSE(recognize({a, b}, {}));
}

TEST(Segmentation, ExtractRejectsEmptyRanges) {
  const Demonstration d = yoyo_playing(Vec3(10, -45, -15), 1).done(kYoyo);
  EXPECT_THROW(extract(d, 5, 5), InputError);
  EXPECT_THROW(extract(d, 0, d.samples.size()), InputError);
}

}  // namespace
}  // namespace cogil

// learning: behavior generalization (eqs 35-51, Tables 1-3): feature scores and their argmax.
#pragma once

#include <array>
#include <iosfwd>
#include <vector>

#include "core/features.h"
#include "core/types.h"

namespace cogil {

// Probability scores P_pre, P_internal, P_post of eqs 39-41; index k holds Table 1's feature k+1.
struct FeatureScores {
  std::array<double, 4> pre{}, post{};
  std::array<double, 3> internal{};
};

// The constants of the scores. Distances are to the nearest point of the object's box (zero
// inside), so "at the object" does not depend on the object's size.
namespace generalization {
// Table 2's distance threshold: the Kinect hand joint sits in the palm, about 8 cm behind the
// fingertips, so a hand joint within 8 cm of the surface means the hand is at the object.
inline constexpr double kNear = 8.0;  // cm
// Eq 48 with d0 = 0 (the surface itself): k1 = kNear^2 / ln 2 makes F1 = 0.5 exactly at the
// distance threshold, so Table 2's threshold and the generalization threshold 0.5 agree.
inline constexpr double kK1 = kNear * kNear / 0.69314718055994531;  // 92.3 cm^2
// Eq 49, "keep the distance": d0 = 15 cm, a pre-grasp standoff (the hand held about a hand's
// length from the object), and k2 gives 0.5 at 5 cm either side. A fixed d0 (eq 49 shares eq 48's
// constant form): a set's own median would let a few reaches that happen to start equally far
// away pass for "keeping" that distance.
inline constexpr double kKeepDistance = 15.0;                                         // cm
inline constexpr double kKeepTolerance = 5.0;                                         // cm
inline constexpr double kK2 = kKeepTolerance * kKeepTolerance / 0.69314718055994531;  // 36.1
// The start and end positions are means over this fraction of the samples (at least one), which
// halves a depth camera's jitter without blurring the motion.
inline constexpr double kEndFraction = 0.05;
// Internal constraints compare trajectories resampled to this many samples, uniform in time.
inline constexpr std::size_t kShapeSamples = 100;
// Eq 51 for feature 1 (similar dynamics): the normalized shape is what a point attractor cannot
// reproduce: the trajectory minus its start and minus its best monotone progress along the
// straight line to its end, divided by its RMS; kv1 gives 0.5 at an RMS matched distance of half
// the shapes' own RMS size. (Measured on the bundled sets: yo-yo motions 0.1-0.4 apart, reaches
// with and without an arc 0.5-0.9.)
inline constexpr double kShapeHalf = 0.5;
inline constexpr double kKv1 = kShapeHalf * kShapeHalf / 0.69314718055994531;
// A motion whose end is within a quarter of its extent from its start is cyclic: its shape keeps
// all but the linear drift from start to end.
inline constexpr double kCyclicChord = 0.25;
// A trajectory whose shape has an RMS below 2 cm (four times a depth camera's jitter) has no
// dynamics of its own: a point attractor reproduces it, and it scores zero with any other.
inline constexpr double kShapeFloor = 2.0;  // cm
// Eq 51 for feature 2 (same trajectory), in the original space: 0.5 at an RMS matched distance
// of 2 cm between two demonstrations, the difference of two recordings of one path through a
// depth camera (about 1 cm) with margin. Human repetitions that differ by more (a yo-yo throw's
// depth varies by 10%) are similar dynamics, not the same trajectory.
inline constexpr double kSameHalf = 2.0;  // cm
inline constexpr double kKv2 = kSameHalf * kSameHalf / 0.69314718055994531;
// Feature 3: the hand stayed at least 5 cm (a palm's half width) from every obstacle although the
// straight line from its start to its end came closer: the demonstration avoided the obstacle.
inline constexpr double kObstacleMargin = 5.0;  // cm
}  // namespace generalization

// Scores every feature of Table 1 over a set of demonstrations of one behavior (Tables 2-3):
//  pre/post 1  mean of exp(-d^2 / k1), d from the hand at the start (end) to the target at its
//              start (end) position (eq 48);
//  pre/post 2  mean of exp(-(d - d0)^2 / k2), d0 = kKeepDistance (eq 49);
//  pre/post 3  share with the gripper closed there and d < kNear (object in hand);
//  pre/post 4  share with the opened signal: post, the gripper ends open after having been
//              closed (the object was released); pre, the gripper opens within the first
//              kEndFraction of the demonstration;
//  internal 1  mean over all pairs of exp(-DTW^2 / kv1) between normalized shapes (eqs 50-51);
//  internal 2  the same between the trajectories in the original space (cm);
//  internal 3  share of demonstrations that avoided an obstacle by kObstacleMargin.
// Eq 50 uses the first row of the DTW matrix, which depends on which demonstration came first;
// every pair is used here, and sums run over sorted terms, so the scores are bit-for-bit the same
// for any order of the demonstrations. Throws InputError for an empty set.
FeatureScores score(const std::vector<Demonstration>& demonstrations);

// Eqs 42-45: the feature with the largest score in each group, 0 when all are below `threshold`.
// A tie goes to the higher number: feature 3's criterion contains feature 1's distance test
// (Table 2), so when both are certain the more specific one is the common feature.
Features generalize(const FeatureScores& scores, double threshold = 0.5);

// Distance from a point to a box standing on its footprint `position` (zero inside).
double distance_to_box(const Vec3& point, const Vec3& position, const Vec3& size);

}  // namespace cogil

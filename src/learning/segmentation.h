// learning: segmentation of a demonstrated sequence into basic behaviors, and their recognition.
#pragma once

#include <string>
#include <vector>

#include "core/expected.h"
#include "core/types.h"
#include "learning/features.h"

namespace cogil {

namespace segmentation {
// Hand speed is the central difference of positions over +-kSmoothing s after a moving average
// over the same half-width: a 30 Hz depth camera's jitter then adds about 1-2 cm/s.
inline constexpr double kSmoothing = 0.1;  // s
// The hand rests when its speed stays below max(kRestSpeed, kRestFraction x peak speed) for at
// least kMinRest: a pause, not the instantaneous turn of a yo-yo throw.
inline constexpr double kRestSpeed = 5.0;  // cm/s
inline constexpr double kRestFraction = 0.1;
inline constexpr double kMinRest = 0.25;  // s
inline constexpr double kRestGap = 0.15;  // s: rests this close merge (jitter blips)
// A gripper event outside any rest makes a gripper segment of +-kGripHalf around it.
inline constexpr double kGripHalf = 0.15;   // s
inline constexpr double kMinSegment = 0.2;  // s: shorter pieces merge into their neighbour
}  // namespace segmentation

// Smoothed hand speed at every sample, cm/s.
std::vector<double> hand_speed(const Demonstration& demonstration);

// Sample indices splitting the sequence, first 0 and last samples.size() - 1. Gripper events
// (grip changes) are boundaries: the rest around an event (or +-kGripHalf) becomes a segment of
// its own (grasping, releasing); any other rest splits at its speed minimum (velocity minima).
std::vector<std::size_t> segment_boundaries(const Demonstration& sequence);

// Samples [begin, end] (both included: neighbouring segments share their boundary sample) as a
// demonstration of their own. The target's start and end are estimated: it stays where it is
// until the gripper closes, then moves rigidly with the hand until the gripper opens; an object
// that moved without being held (pushed) is taken to reach target.end in the final segment.
Demonstration extract(const Demonstration& sequence, std::size_t begin, std::size_t end);

struct Segment {
  std::size_t begin = 0, end = 0;  // sample indices in the sequence, both included
  Demonstration demonstration;
};
std::vector<Segment> segment(const Demonstration& sequence);

struct KnownBehavior {
  std::string name;
  Features features;
};

// The k-th segment of every demonstration of one sequence, generalized together.
struct SegmentGroup {
  std::vector<Segment> instances;  // one per sequence
  FeatureScores scores;
  Features features;
  std::vector<std::string> matches;  // known behaviors with these features; empty = unknown
};

// Segments every demonstration of the same sequence (Experiment 2 demonstrates it at five
// locations), groups the k-th segments, generalizes each group and matches it against the
// known behaviors: equal pre-condition and post-result, and equal internal constraint unless
// the group has a single instance (one demonstration cannot show a shared shape). No groups, and
// why, when the demonstrations do not split into the same number of segments.
Expected<std::vector<SegmentGroup>> recognize(const std::vector<Demonstration>& sequences,
                                              const std::vector<KnownBehavior>& known);

}  // namespace cogil

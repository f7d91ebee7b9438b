// teaching: teaching a behavior from demonstrations (Chapter III's generalization, Experiments
// 1-2): read and validate the files, segment whole sequences, score and generalize (eqs 35-51), fit
// the models generation needs (Table 5, the 3B record) and store the behavior in one transaction.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/json_field.h"
#include "core/types.h"
#include "learning/coaching.h"
#include "learning/features.h"
#include "memory/library.h"

namespace cogil {

// A demonstration and the file it came from (errors name the file).
struct DemonstrationFile {
  std::string path;
  Demonstration demonstration;
};

// CONTRACT.md's JSON, or a CSV of samples with its JSON beside (learning/csv.h). Every error is
// an InputError naming the file, the field and the value.
DemonstrationFile read_demonstration_file(const std::string& path);

// What the demonstrations were generalized as.
enum class LessonKind {
  demonstrations,  // each file demonstrates the behavior itself
  segments,        // the files demonstrate a whole sequence; one segment is the new behavior
  cycles,          // one file of repeated motions, split into its cycles (Figs 95-97)
};
const char* to_string(LessonKind kind);

// One segment group of a demonstrated sequence (Experiment 2).
struct SegmentSummary {
  Features features;
  std::vector<std::string> matches;  // stored behaviors it is recognised as; empty = the new one
};

struct Lesson {
  Behavior behavior;  // ready to store: features, models (JSON text), provenance
  FeatureScores scores;
  Features features;
  std::size_t files = 0;
  LessonKind kind = LessonKind::demonstrations;
  std::vector<Demonstration> examples;  // what was generalized: the files, the segments or cycles
  std::vector<SegmentSummary> segments;
  std::optional<PushPointModel> coaching;  // pushing taught by physical coaching (Exp 1B)
  double dmp_rms = 0;  // cm: RMS distance of the DMP's rollouts from the examples
};

namespace teaching {
inline constexpr double kPushSuccess = 5.0;    // cm moved along the direction (CONTRACT.md)
inline constexpr double kBasisPerSecond = 15;  // DMP basis functions per second of motion
inline constexpr int kMinBasis = 10, kMaxBasis = 60;
inline constexpr double kLatentVariance = 0.99;  // PCA keeps this share of the variance
}  // namespace teaching

// Learns `name` from the files without writing anything. `known` are the library's behaviors,
// against which the segments of a demonstrated sequence are recognised. A file whose "behavior"
// differs from `name` must be such a sequence (known behaviors around exactly one new one);
// otherwise it is an InputError naming the file, the field and the label.
Lesson learn_behavior(const std::string& name, const std::vector<DemonstrationFile>& files,
                      const std::vector<Behavior>& known);

// learn_behavior() with the library's behaviors, then one transaction: on any error the library
// is left as it was. Returns the lesson with the stored record.
Lesson teach(BehaviorLibrary& library, const std::string& name,
             const std::vector<DemonstrationFile>& files);

// CONTRACT.md's teach document: {"behavior", "demonstrations", "scores", "features", "stored"}
// plus "kind", "examples", "segments", "method", "models", "coaching".
Json to_json(const Lesson& lesson, bool stored);
Json scores_json(const FeatureScores& scores);

}  // namespace cogil

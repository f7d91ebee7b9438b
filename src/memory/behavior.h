// memory: the behavior record of Table 4 and Experiment 3B, and the feature numbers of Table 1.
#pragma once

#include <optional>
#include <string>

#include "core/features.h"
#include "core/types.h"
#include "primitives/dmp.h"
#include "primitives/reproduction.h"
#include "primitives/rhythmic_dmp.h"

namespace cogil {

// The models a behavior's generation methods need (the 3B record's original model), parsed once
// from the stored JSON when the behavior is read (parse_learned_models).
struct LearnedModels {
  std::optional<Dmp> dmp;                    // "dmp": eqs 71-72 in the original space
  std::optional<Reproduction> reproduction;  // "reproduction": eqs 68-70
  // "rhythmic": eqs 19-22, taught from a periodic demonstration, and how many cycles it showed.
  std::optional<RhythmicDmp> rhythmic;
  int cycles = 0;
  // "displacement": where the demonstrations ended relative to where they started, when that and
  // not the object set the goal (a lift, with the object in hand, goes as high as the teacher
  // lifted it).
  std::optional<Vec3> displacement;
  std::optional<Vec3> push_offset;  // "coaching"."push_offset": the coached push point (Exp. 1B)
};

// The models of `original_model` (JSON text; "" is none). InputError naming `where` when the
// text is not a valid model.
LearnedModels parse_learned_models(const std::string& original_model, const std::string& where);

inline constexpr const char* kStarting = "starting";
inline constexpr const char* kEnding = "ending";

struct Behavior {
  int id = 0;
  std::string name;
  Condition pre = Condition::unnecessary;
  InternalConstraint internal = InternalConstraint::unnecessary;
  Condition post = Condition::unnecessary;
  std::optional<std::string> prerequisite;  // Table 4's column, null for basic behaviors
  // The 3B record: models the generation methods need, as JSON text ("" when absent).
  std::string original_model;     // regression model in the original data space
  std::string latent_model;       // regression model in the latent (PCA) space
  std::string projection_matrix;  // PCA projection from the original to the latent space
  LearnedModels models;           // original_model, parsed
  // Provenance.
  int demonstrations = 0;
  std::string source = "manual";  // manual | observation | coaching | synthetic | builtin
  std::string created;            // ISO 8601 UTC
  double cost = 1.0;              // weight of entering this behavior in the graph (Future Work)

  Features features() const { return {pre, internal, post}; }
  bool is_terminal() const { return name == kStarting || name == kEnding; }
};

// A behavior entered by hand with its features only, as the teacher adds "grasping" in
// Experiment 2 (source "manual", no models).
Behavior manual_behavior(std::string name, Features features);
// The same with Table 1's numbers, as a teacher enters them: InputError for a number outside
// Table 1.
Behavior manual_behavior(std::string name, int pre, int internal, int post);

}  // namespace cogil

#include "core/json_field.h"

namespace cogil {
// {"id", "name", "pre", "post", "internal", "prerequisite", "demonstrations", "source", "created",
//  "cost", "models": {"original", "latent", "projection"} (only those present)}
Json to_json(const Behavior& behavior);
}  // namespace cogil

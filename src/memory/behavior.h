// memory: the behavior record of Table 4 and Experiment 3B, and the feature numbers of Table 1.
#pragma once

#include <optional>
#include <string>
#include <utility>

namespace cogil {

// Pre-conditions and post-results share one numbering (Table 1, post-results read as 1..4).
enum class Condition : int {
  unnecessary = 0,
  minimize_distance = 1,   // minimize the distance between the hand and the target position
  keep_distance = 2,       // keep the distance between the hand and the target position
  object_in_hand = 3,      // post: grasp the object
  object_not_in_hand = 4,  // post: release the object
  terminal = 999,          // the pre-condition of "ending" (Table 4): provided by nothing
};

enum class InternalConstraint : int {
  unnecessary = 0,
  similar_dynamics = 1,    // keep similar dynamics
  same_trajectory = 2,     // generate the same trajectory
  obstacle_clearance = 3,  // keep the distance to the obstacle above a predefined value
};

const char* describe_condition(int value);
const char* describe_internal(int value);
bool is_valid_condition(int value);
bool is_valid_internal(int value);

inline constexpr const char* kStarting = "starting";
inline constexpr const char* kEnding = "ending";

struct Behavior {
  int id = 0;
  std::string name;
  int pre = 0;
  int internal = 0;
  int post = 0;
  std::optional<std::string> prerequisite;  // Table 4's column, null for basic behaviors
  // The 3B record: models the generation methods need, as JSON text ("" when absent).
  std::string original_model;     // regression model in the original data space
  std::string latent_model;       // regression model in the latent (PCA) space
  std::string projection_matrix;  // PCA projection from the original to the latent space
  // Provenance.
  int demonstrations = 0;
  std::string source = "manual";  // manual | observation | coaching | synthetic | builtin
  std::string created;            // ISO 8601 UTC
  double cost = 1.0;              // weight of entering this behavior in the graph (Future Work)

  bool is_terminal() const { return name == kStarting || name == kEnding; }
};

// A behavior entered by hand with its features only, as the teacher adds "grasping" in
// Experiment 2 (source "manual", no models).
inline Behavior manual_behavior(std::string name, int pre, int internal, int post) {
  Behavior b;
  b.name = std::move(name);
  b.pre = pre;
  b.internal = internal;
  b.post = post;
  return b;
}

}  // namespace cogil

#include "core/json_field.h"

namespace cogil {
// {"id", "name", "pre", "post", "internal", "prerequisite", "demonstrations", "source", "created",
//  "cost", "models": {"original", "latent", "projection"} (only those present)}
Json to_json(const Behavior& behavior);
}  // namespace cogil

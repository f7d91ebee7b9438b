#include "memory/behavior.h"

namespace cogil {

const char* describe_condition(int value) {
  switch (static_cast<Condition>(value)) {
    case Condition::unnecessary:
      return "unnecessary";
    case Condition::minimize_distance:
      return "minimize the distance between the hand and the target";
    case Condition::keep_distance:
      return "keep the distance between the hand and the target";
    case Condition::object_in_hand:
      return "object in hand";
    case Condition::object_not_in_hand:
      return "object not in hand";
    case Condition::terminal:
      return "end of a sequence";
  }
  return "unknown";
}

const char* describe_internal(int value) {
  switch (static_cast<InternalConstraint>(value)) {
    case InternalConstraint::unnecessary:
      return "unnecessary";
    case InternalConstraint::similar_dynamics:
      return "keep similar dynamics";
    case InternalConstraint::same_trajectory:
      return "generate the same trajectory";
    case InternalConstraint::obstacle_clearance:
      return "keep the distance to the obstacle";
  }
  return "unknown";
}

bool is_valid_condition(int value) {
  return (value >= 0 && value <= 4) || value == 999;
}
bool is_valid_internal(int value) {
  return value >= 0 && value <= 3;
}

}  // namespace cogil

namespace cogil {

Json to_json(const Behavior& b) {
  Json j = {{"id", b.id},
            {"name", b.name},
            {"pre", b.pre},
            {"post", b.post},
            {"internal", b.internal},
            {"prerequisite", b.prerequisite ? Json(*b.prerequisite) : Json(nullptr)},
            {"demonstrations", b.demonstrations},
            {"source", b.source},
            {"created", b.created},
            {"cost", b.cost}};
  Json models = Json::object();
  auto add = [&](const char* key, const std::string& text) {
    if (text.empty()) return;
    const Json parsed = Json::parse(text, nullptr, false);
    models[key] = parsed.is_discarded() ? Json(text) : parsed;
  };
  add("original", b.original_model);
  add("latent", b.latent_model);
  add("projection", b.projection_matrix);
  if (!models.empty()) j["models"] = models;
  return j;
}

}  // namespace cogil

#include "core/features.h"

#include <ostream>
#include <stdexcept>

#include "core/error.h"

namespace cogil {

std::optional<Condition> condition_from_int(int value) {
  if ((value >= 0 && value <= 4) || value == to_int(Condition::terminal))
    return static_cast<Condition>(value);
  return std::nullopt;
}

std::optional<InternalConstraint> internal_from_int(int value) {
  if (value >= 0 && value <= 3) return static_cast<InternalConstraint>(value);
  return std::nullopt;
}

Condition parse_condition(int value, const std::string& where, const std::string& field) {
  if (const auto c = condition_from_int(value)) return *c;
  throw_input_error(where, field, std::to_string(value), "is not a condition of Table 1 (0..4)");
}

InternalConstraint parse_internal(int value, const std::string& where, const std::string& field) {
  if (const auto c = internal_from_int(value)) return *c;
  throw_input_error(where, field, std::to_string(value),
                    "is not an internal constraint of Table 1 (0..3)");
}

const char* describe(Condition condition) {
  switch (condition) {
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

const char* describe(InternalConstraint constraint) {
  switch (constraint) {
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

Features table1(int pre, int internal, int post) {
  const auto p = condition_from_int(pre), q = condition_from_int(post);
  const auto i = internal_from_int(internal);
  if (!p || !q || !i)
    throw std::logic_error("{" + std::to_string(pre) + ", " + std::to_string(internal) + ", " +
                           std::to_string(post) + "} are not Table 1's numbers");
  return {*p, *i, *q};
}

std::string to_string(const Features& f) {
  return "{" + std::to_string(to_int(f.pre)) + ", " + std::to_string(to_int(f.internal)) + ", " +
         std::to_string(to_int(f.post)) + "}";
}

Json features_json(const Features& f) {
  return {{"pre", to_int(f.pre)}, {"internal", to_int(f.internal)}, {"post", to_int(f.post)}};
}

std::ostream& operator<<(std::ostream& out, const Features& f) {
  return out << to_string(f);
}

}  // namespace cogil

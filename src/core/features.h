// core: Table 1's feature values (post-results read as 1..4), shared by learning (what the
// demonstrations show), memory (what a behavior stores), planning (pre/post matching) and motion
// (Table 5's choice of a generation method). JSON and SQLite keep them as Table 1's numbers.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>

#include "core/json_field.h"

namespace cogil {

// Pre-conditions and post-results share one numbering.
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

constexpr int to_int(Condition c) {
  return static_cast<int>(c);
}
constexpr int to_int(InternalConstraint c) {
  return static_cast<int>(c);
}

// Table 1's number, or nothing when `value` is not one (conditions 0..4 and 999, internal 0..3).
std::optional<Condition> condition_from_int(int value);
std::optional<InternalConstraint> internal_from_int(int value);
// The same for outside data: InputError naming `where`, `field` and the value.
Condition parse_condition(int value, const std::string& where, const std::string& field);
InternalConstraint parse_internal(int value, const std::string& where, const std::string& field);

const char* describe(Condition condition);
const char* describe(InternalConstraint constraint);

// A behavior's three features, {pre, internal, post} as the dissertation writes them.
struct Features {
  Condition pre = Condition::unnecessary;
  InternalConstraint internal = InternalConstraint::unnecessary;
  Condition post = Condition::unnecessary;
  bool operator==(const Features&) const = default;
};
// Features from Table 1's numbers, as the dissertation prints them ({1, 0, 3}); numbers outside
// Table 1 are a programming error (logic_error).
Features table1(int pre, int internal, int post);
std::string to_string(const Features& features);  // "{1, 0, 3}"
Json features_json(const Features& features);     // {"pre": 1, "internal": 0, "post": 3}
std::ostream& operator<<(std::ostream& out, const Features& features);

}  // namespace cogil

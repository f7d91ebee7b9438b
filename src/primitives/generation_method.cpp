#include "primitives/generation_method.h"

#include <string>

#include "core/error.h"

namespace cogil {

namespace {
constexpr std::pair<GenerationMethod, const char*> kNames[] = {
    {GenerationMethod::attractor, "attractor"},
    {GenerationMethod::potential_field, "potential_field"},
    {GenerationMethod::close_gripper, "close_gripper"},
    {GenerationMethod::open_gripper, "open_gripper"},
    {GenerationMethod::dmp, "dmp"},
    {GenerationMethod::potential_field_dmp, "potential_field_dmp"},
    {GenerationMethod::reproduction, "reproduction"},
    {GenerationMethod::rhythmic_dmp, "rhythmic_dmp"},
    {GenerationMethod::ompl, "ompl"},
};
}  // namespace

const char* to_string(GenerationMethod method) {
  for (const auto& [m, name] : kNames)
    if (m == method) return name;
  return "unknown";
}

std::optional<GenerationMethod> generation_method_from_string(std::string_view text) {
  for (const auto& [m, name] : kNames)
    if (text == name) return m;
  return std::nullopt;
}

GenerationMethod method_for(int internal, int post, bool obstacles_present, bool holding) {
  if (internal < 0 || internal > 3)
    throw_input_error("Table 5", "internal constraint", std::to_string(internal),
                      "is not one of 0..3 (Table 1)");
  if (post < 0 || post > 4)
    throw_input_error("Table 5", "post-result", std::to_string(post),
                      "is not one of 0..4 (Table 1)");
  return method_for(static_cast<InternalConstraint>(internal), static_cast<Condition>(post),
                    obstacles_present, holding);
}

GenerationMethod method_for(InternalConstraint internal, Condition post, bool obstacles_present,
                            bool holding, bool periodic) {
  using I = InternalConstraint;
  if (internal == I::same_trajectory) return GenerationMethod::reproduction;
  if (internal == I::similar_dynamics && periodic) return GenerationMethod::rhythmic_dmp;
  if (post == Condition::object_in_hand && holding)
    return method_for(internal, Condition::minimize_distance, obstacles_present);
  if (post == Condition::object_in_hand) return GenerationMethod::close_gripper;
  if (post == Condition::object_not_in_hand) return GenerationMethod::open_gripper;
  if (internal == I::similar_dynamics && post == Condition::unnecessary)
    return GenerationMethod::rhythmic_dmp;
  const bool avoid =
      post == Condition::keep_distance || internal == I::obstacle_clearance || obstacles_present;
  if (internal == I::similar_dynamics)
    return avoid ? GenerationMethod::potential_field_dmp : GenerationMethod::dmp;
  return avoid ? GenerationMethod::potential_field : GenerationMethod::attractor;
}

}  // namespace cogil

// primitives: Table 5's choice of a generation method from a behavior's internal constraint and
// post-result (Table 1 numbering).
#pragma once

#include <optional>
#include <string_view>

#include "core/features.h"

namespace cogil {

enum class GenerationMethod {
  attractor,            // eqs 66-67
  potential_field,      // attractor + impedance field
  close_gripper,        // Table 1 post-result 3, "grasp the object"
  open_gripper,         // post-result 4, "release the object"
  dmp,                  // eqs 71-72
  potential_field_dmp,  // eq 73, Appendix B
  reproduction,         // eqs 68-70, "generate the same trajectories"
  rhythmic_dmp,         // eqs 19-22
  ompl,  // beyond the seed: a global planner's way around obstacles (global_planning)
};

const char* to_string(GenerationMethod method);
std::optional<GenerationMethod> generation_method_from_string(std::string_view text);

// Table 5 as printed, Table 1's post-results read as 0..4 (its "1, 3, 3, 4" is a misprint):
//   internal 2 (same trajectory)              -> reproduction, whatever the post-result;
//   post 3 / 4 (grasp / release)              -> close_gripper / open_gripper;
//   internal 0, post 1                        -> attractor;   internal 1, post 1 -> dmp;
//   internal 0, post 2                        -> potential_field;
//   internal 1, post 2                        -> potential_field_dmp.
// Outside the printed rows:
//   obstacles_present (the command says avoid obstacles) turns post 1 into the potential-field
//   row, as post 2 does;
//   internal 3 ("keep the distance to the obstacle") is the potential-field row of internal 0;
//   post 0 (no goal to reach): internal 1 -> rhythmic_dmp, whatever the obstacles: similar
//   dynamics without a goal is the periodic primitive (Table 4's yo-yo motion, post 0, generated
//   "by DMP" in Experiment 2); internal 0 -> the post-1 row (attractor, or potential_field with
//   obstacles), toward whatever goal the caller gives;
//   holding (the pre-condition is 3 too: the object is already in hand) with post 3: the gripper
//   is closed already, so the motion is the post-1 row's (dmp for internal 1). Table 5 prints
//   close_gripper for internal 1, post 3, but Experiment 2 generates the learned yo-yo motion
//   {3, 1, 3} "by DMP"; the gripper stays closed;
//   periodic (the behavior was taught from a periodic demonstration, split into its cycles): it
//   has no goal of its own, whatever its post-result says of the object, so internal 1 is the
//   rhythmic row as with post 0.
GenerationMethod method_for(InternalConstraint internal, Condition post,
                            bool obstacles_present = false, bool holding = false,
                            bool periodic = false);
// The same with Table 1's numbers: InputError for internal outside 0..3 or post outside 0..4.
GenerationMethod method_for(int internal, int post, bool obstacles_present = false,
                            bool holding = false);

}  // namespace cogil

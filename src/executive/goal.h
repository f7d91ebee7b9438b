// executive: the steps every goal of a command goes through before an arm is tried: its target
// in the scene, its behavior sequence, and the words the executive answers with.
#pragma once

#include <string>
#include <vector>

#include "executive/executive.h"

namespace cogil {

// The scene's box the command names ("the object": the scene's only object). InputError naming
// `scene_file` when the scene lacks it.
const Box& find_target(const Scene& scene, const std::string& scene_file, const Command& command);

// The behaviors of the sequence, in its order.
BehaviorSequence sequence_behaviors(const std::vector<Behavior>& all,
                                    const SequenceResult& sequence);

// "would collide with the obstacle (link 3 against post) at via point 12 of reaching" ...
std::string what(const Rehearsal& r);
std::string what(const Attempt& a);

// "push the box to the right"
std::string task_words(const Command& c);

// The task parameters of eq 52 for a goal on `target` in `scene`.
Task goal_task(const PlanOptions& options, const Command& goal, const Box& target,
               const Scene& scene);

// The learning answer: the command teaches, or a behavior on the way is not learned.
void ask_to_be_taught(Plan& plan, const Command& command, const SequenceResult& sequence);

}  // namespace cogil

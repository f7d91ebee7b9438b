#include "teaching/dialogue.h"

#include <algorithm>

#include "core/error.h"
#include "core/files.h"
#include "executive/executive.h"
#include "language/command.h"
#include "language/dialogue.h"
#include "planning/behavior_graph.h"
#include "robot/robot_model.h"

namespace cogil {
namespace {

std::string ordinal(int which) {
  const auto& words = ordinal_words();
  return words[static_cast<std::size_t>(std::clamp(which, 1, int(words.size())) - 1)];
}

}  // namespace

Dialogue::Dialogue(BehaviorLibrary& library, std::optional<DialogueWorld> world)
    : library_(&library), world_(std::move(world)) {}

std::string Dialogue::reply(const std::string& sentence) {
  if (const auto c = parse_dialogue_cue(sentence)) return cue(*c);
  const Expected<Command> command = try_parse_command(sentence);
  if (!command) return "Sorry, I did not understand: " + command.error();
  if (!command->learning) return answer(*command);
  name_ = command->goal;
  files_.clear();
  which_ = 0;
  recording_ = false;
  return "I will watch you demonstrate the '" + name_ +
         "' behavior. Tell me which demonstration it is.";
}

std::string Dialogue::cue(const DialogueCue& c) {
  if (c.kind == CueKind::end_of_demonstrations) return finish();
  if (name_.empty()) return "Tell me first which behavior you will show me.";
  switch (c.kind) {
    case CueKind::demonstration:
      which_ = c.ordinal;
      return "Show me the " + ordinal(which_) + " demonstration of '" + name_ +
             "'. Say \"I am ready\" when you start.";
    case CueKind::ready:
      if (which_ == 0) which_ = int(files_.size()) + 1;
      recording_ = true;
      recorded_ = false;
      return "Recording the " + ordinal(which_) + " demonstration.";
    case CueKind::stop_recording: {
      if (!recording_) return "I am not recording.";
      recording_ = false;
      const int which = which_;
      which_ = 0;
      if (!recorded_) return "I saw no demonstration while recording.";
      const Demonstration& d = files_.back().demonstration;
      char text[160];
      std::snprintf(
          text, sizeof text, "Stopped recording. The %s demonstration has %zu samples over %.1f s.",
          ordinal(which).c_str(), d.samples.size(), d.samples.back().t - d.samples.front().t);
      return text;
    }
    case CueKind::end_of_demonstrations:
      break;
  }
  return "";
}

std::string Dialogue::reply(const Expected<DemonstrationFile>& demonstration) {
  if (!recording_) return "Say \"I am ready\" before you demonstrate.";
  if (!demonstration) return "I cannot use that demonstration: " + demonstration.error();
  files_.push_back(*demonstration);
  recorded_ = true;
  return "I see the demonstration in " + demonstration->path + ".";
}

std::string Dialogue::finish() {
  if (name_.empty()) return "You have not told me what you will show me.";
  if (files_.empty()) return "I have seen no demonstration of '" + name_ + "' yet.";
  const std::string name = name_;
  name_.clear();
  recording_ = false;
  std::vector<DemonstrationFile> files = std::move(files_);
  files_.clear();
  // The demonstrations are the teacher's input: when they cannot be generalized, say why.
  try {
    const Lesson lesson = teach(*library_, name, files);
    learned_.push_back(to_json(lesson, true));
    const Behavior& b = lesson.behavior;
    return "I learned '" + name + "' from " + std::to_string(lesson.files) +
           " demonstrations: pre-condition " + std::to_string(to_int(b.pre)) + " (" +
           describe(b.pre) + "), internal constraint " + std::to_string(to_int(b.internal)) + " (" +
           describe(b.internal) + "), post-result " + std::to_string(to_int(b.post)) + " (" +
           describe(b.post) + "). It is in my library.";
  } catch (const InputError& e) {
    return "I could not learn '" + name + "': " + e.what();
  }
}

std::string Dialogue::answer(const Command& command) {
  if (world_) {
    try {
      return plan_task(*library_, world_->robot, world_->scene, world_->scene_name, command)
          .message;
    } catch (const InputError& e) {  // the command names an object the scene lacks
      return std::string("Sorry, I did not understand: ") + e.what();
    }
  }
  const SequenceResult r = find_sequence(BehaviorGraph(library_->behaviors()), command.goal);
  if (!r.missing.empty())
    return "I have not learned '" + r.missing.front() + "' yet. Please demonstrate it.";
  if (r.sequence.empty()) return "I cannot build a behavior sequence: " + r.reason + ".";
  std::string seq;
  for (const auto& b : r.sequence) seq += (seq.empty() ? "" : ", ") + b;
  return "I know how: " + seq + ". Give me a scene to plan the motion.";
}

}  // namespace cogil

#include "teaching/stream_dialogue.h"

#include "language/dialogue.h"

namespace cogil {

StreamDialogue::StreamDialogue(Dialogue& dialogue, const AcquireInputs& stream,
                               const RobotModel& robot, std::string source)
    : dialogue_(dialogue), stream_(stream), robot_(robot), source_(std::move(source)) {}

std::string StreamDialogue::say(const std::string& sentence, double t, Json& turn) {
  const auto cue = parse_dialogue_cue(sentence);
  if (cue && cue->kind == CueKind::stop_recording && dialogue_.recording() && ready_at_) {
    const std::string where = source_ + "@" + std::to_string(*ready_at_) + "-" + std::to_string(t);
    try {
      Acquired a = acquire_demonstration(stream_, robot_, *ready_at_, t);
      a.demonstration.behavior = dialogue_.behavior();  // the one announced
      turn["acquired"] = to_json(a);
      turn["seen"] = dialogue_.reply(DemonstrationFile{where, a.demonstration});
    } catch (const InputError& e) {
      turn["seen"] = dialogue_.reply(Unexpected{e.what()});
    }
  }
  const std::string said = dialogue_.reply(sentence);
  if (cue && cue->kind == CueKind::ready && dialogue_.recording()) ready_at_ = t;
  return said;
}

}  // namespace cogil

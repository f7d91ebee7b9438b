// teaching: Appendix E's learning dialogue with the teacher's side from a recorded skeleton stream
// and timed cues ("12.5 I am ready"): at each "Stop recording" the stream's window since "I am
// ready" is acquired (acquire.h) and shown to the dialogue as the demonstration. `cogil dialogue
// --skeleton --cues` and the dashboard's recording both run it.
#pragma once

#include <optional>
#include <string>

#include "teaching/acquire.h"
#include "teaching/dialogue.h"

namespace cogil {

class StreamDialogue {
 public:
  // `source` names the stream in the demonstrations' file names ("stream.csv@1.5-3.2").
  StreamDialogue(Dialogue& dialogue, const AcquireInputs& stream, const RobotModel& robot,
                 std::string source);

  // The robot's answer to `sentence` said at stream time `t`. When it closes a recording window,
  // `turn` gains "acquired" (the mapping's report) and "seen" (the answer to the demonstration).
  std::string say(const std::string& sentence, double t, Json& turn);

 private:
  Dialogue& dialogue_;
  const AcquireInputs& stream_;
  const RobotModel& robot_;
  std::string source_;
  std::optional<double> ready_at_;
};

}  // namespace cogil

// teaching: the learning dialogue of Appendix E ("Usage: Learning") and generation commands, turn by
// turn. The same object serves typed and spoken sentences (cli/dialogue_cmd.cpp):
//   I will show you how to use the reaching the object behavior
//   That's the first demonstration / I am ready / <demonstration file> / Stop recording  (repeat)
//   That's the end of the demonstrations          -> generalize and store (one transaction)
// Generation commands are answered with the plan's message (with a scene) or the sequence / what
// must be taught.
#pragma once

#include <string>
#include <vector>

#include "teaching/teach.h"
#include "language/command.h"
#include "language/dialogue.h"

namespace cogil {

class Dialogue {
 public:
  // `scene` may be empty: commands are then only sequenced.
  Dialogue(std::string library, std::string scene);

  // The robot's answer to one sentence or demonstration file path.
  std::string reply(const std::string& line);

  // to_json(Lesson) of every behavior learned so far.
  const Json& learned() const { return learned_; }

 private:
  std::string cue(const DialogueCue& cue);
  std::string demonstration(const std::string& path);
  std::string finish();
  std::string answer(const Command& command);

  std::string library_, scene_;
  std::string name_;  // the behavior being demonstrated, "" when none
  int which_ = 0;     // the announced demonstration (1 = first), 0 when none
  bool recording_ = false, recorded_ = false;
  std::vector<DemonstrationFile> files_;
  Json learned_ = Json::array();
};

}  // namespace cogil

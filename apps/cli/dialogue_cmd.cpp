// `cogil dialogue`: Appendix E's learning dialogue and generation commands (teaching/dialogue.h),
// one turn a line on stdin. A line naming a .wav file is a spoken turn: recognised
// (speech/listen.h) and answered like the typed sentence, or "I did not understand" when it was not
// a sentence of the grammar. With --speak DIR every answer is also spoken by espeak-ng into
// DIR/NN.wav.
#include <filesystem>

#include "apps/cli/common.h"
#include "core/error.h"
#include "core/files.h"
#include "robot/robot_model.h"
#include "speech/listen.h"
#include "speech/speaker.h"
#include "teaching/dialogue_lines.h"

namespace cogil::cli {
namespace {

bool is_wav(const std::string& line) {
  return line.size() > 4 && line.compare(line.size() - 4, 4, ".wav") == 0;
}

}  // namespace

void add_dialogue_command(CLI::App& app) {
  struct Options {
    std::string library, scene, speak;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "dialogue", "Appendix E's learning dialogue, one sentence (or .wav file) a line on stdin");
  cmd->add_option("--library", options->library, "The library file (SQLite)")->required();
  cmd->add_option("--scene", options->scene, "A scene file: generation commands are planned in it");
  cmd->add_option("--speak", options->speak, "Speak every answer into DIR/NN.wav (espeak-ng)");
  cmd->add_flag("--json", options->json, "Print one JSON document at the end");
  cmd->callback([options] {
    std::optional<DialogueWorld> world;
    if (!options->scene.empty())  // a bad scene is bad input at once
      world = DialogueWorld{read_scene(options->scene), options->scene,
                            read_robot_model(default_robot_urdf())};
    if (!options->speak.empty()) std::filesystem::create_directories(options->speak);
    BehaviorLibrary library(options->library);
    Dialogue dialogue(library, std::move(world));
    Json turns = Json::array();
    for (std::string raw; std::getline(std::cin, raw);) {
      const std::string line = trimmed(raw);
      if (line.empty() || line[0] == '#') continue;
      Json turn = {{"human", line}};
      std::string said;
      if (is_wav(line)) {
        ListenResult heard;
        try {
          heard = listen(line);
        } catch (const InputError& e) {
          heard.reason = e.what();
        }
        turn["heard"] = heard.understood() ? Json(heard.text) : Json();
        said = heard.understood() ? dialogue.reply(heard.text)
                                  : "I did not understand: " + heard.reason + ".";
      } else {
        said = dialogue_turn(dialogue, line);
      }
      turn["robot"] = said;
      if (!options->speak.empty()) {
        char name[16];
        std::snprintf(name, sizeof name, "%02zu.wav", turns.size() + 1);
        const std::string wav = (std::filesystem::path(options->speak) / name).string();
        speak(said, wav);
        turn["spoken"] = wav;
      }
      turns.push_back(turn);
      if (!options->json) {
        if (turn.contains("heard"))
          std::cout << "(heard: "
                    << (turn["heard"].is_null() ? "nothing I understood"
                                                : turn["heard"].get<std::string>())
                    << ")\n";
        std::cout << said << "\n" << std::flush;
      }
    }
    if (options->json) print_json({{"turns", turns}, {"learned", dialogue.learned()}});
  });
}

}  // namespace cogil::cli

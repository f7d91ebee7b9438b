// `cogil dialogue`: Appendix E's learning dialogue and generation commands (teaching/dialogue.h),
// one turn a line on stdin. A line naming a .wav file is a spoken turn: recognised
// (speech/listen.h) and answered like the typed sentence, or "I did not understand" when it was not
// a sentence of the grammar. With --speak DIR every answer is also spoken by espeak-ng into
// DIR/NN.wav. With --skeleton and --cues the teacher's side comes from a cue file of timed lines
// ("12.5 I am ready", a sentence or a .wav each) over a recorded skeleton stream: at each "Stop
// recording" the stream's window since "I am ready" is acquired (teaching/acquire.h) and shown to
// the dialogue as the demonstration.
#include <filesystem>
#include <fstream>
#include <utility>

#include "apps/cli/common.h"
#include "core/error.h"
#include "core/files.h"
#include "robot/robot_model.h"
#include "speech/live.h"
#include "speech/speaker.h"
#include "speech/speaker_profile.h"
#include "teaching/acquire.h"
#include "teaching/dialogue_lines.h"
#include "teaching/stream_dialogue.h"

namespace cogil::cli {
namespace {

const RobotModel& stream_robot() {
  static const RobotModel robot = read_robot_model(default_robot_urdf());
  return robot;
}

std::string lowercase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

bool is_wav(const std::string& line) {
  return line.size() > 4 && line.compare(line.size() - 4, 4, ".wav") == 0;
}

}  // namespace

void add_dialogue_command(CLI::App& app) {
  struct Options {
    std::string library, scene, speak, skeleton, frames, cues, arm = "right", speaker, audio;
    int rate = kRecognizerRate;
    bool json = false, no_accents = false, no_shift = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "dialogue", "Appendix E's learning dialogue, one sentence (or .wav file) a line on stdin");
  cmd->add_option("--library", options->library, "The library file (SQLite)")->required();
  cmd->add_option("--scene", options->scene, "A scene file: generation commands are planned in it");
  cmd->add_option("--speak", options->speak, "Speak every answer into DIR/NN.wav (espeak-ng)");
  cmd->add_option("--skeleton", options->skeleton, "A recorded skeleton stream (cogil acquire)");
  cmd->add_option("--frames", options->frames, "The RGB-D recording of the stream");
  cmd->add_option("--arm", options->arm, "The teacher's arm")
      ->check(CLI::IsMember({"right", "left"}));
  cmd->add_option("--cues", options->cues, "Timed lines (TIME SENTENCE) instead of stdin");
  cmd->add_option("--speaker", options->speaker, "A speaker profile (cogil listen --calibrate)");
  cmd->add_option("--audio", options->audio,
                  "Turns spoken on an audio stream: - for stdin (WAV or raw, as cogil listen -)");
  cmd->add_option("--rate", options->rate, "Sample rate of a raw --audio stream, Hz");
  cmd->add_flag("--json", options->json, "Print one JSON document at the end");
  cmd->add_flag("--no-accents", options->no_accents,
                "Hear only the dictionary's own pronunciations (as cogil listen --no-accents)");
  cmd->add_flag("--no-shift", options->no_shift,
                "The acoustic model without the calibration voices' shift (as cogil listen "
                "--no-shift)");
  cmd->callback([options] {
    if (options->skeleton.empty() != options->cues.empty())
      throw CLI::ValidationError("--skeleton", "--skeleton and --cues go together");
    std::optional<AcquireInputs> stream;
    std::vector<TimedLine> cues;
    if (!options->skeleton.empty()) {  // bad input at once, before the library is opened
      stream.emplace();
      stream->stream = read_skeleton(options->skeleton, {*arm_from_string(options->arm), 0});
      if (!options->frames.empty()) stream->frames = track_objects(options->frames);
      if (!options->scene.empty()) stream->scene = read_scene(options->scene);
      cues = read_timed_lines(options->cues);
    }
    if (!options->audio.empty() && stream)
      throw CLI::ValidationError("--audio", "--audio and --cues do not go together");
    Speaker speaker = options->speaker.empty() ? Speaker{} : read_speaker(options->speaker);
    if (options->no_accents) speaker.recognizer.accents = false;
    if (options->no_shift && speaker.recognizer.mllr == calibration_voices_mllr())
      speaker.recognizer.mllr.clear();
    const ListenOptions& listen_options = speaker.listen;
    // The speaker's adapted model, made when first needed (unadapted: listen()'s shared one).
    std::optional<Recognizer> adapted;
    const auto listen_to = [&](const std::string& wav) {
      if (speaker.default_recognizer()) return listen(wav, listen_options);
      const Audio audio = read_utterance(wav);
      if (!adapted) adapted.emplace(speaker.recognizer);
      return understand(*adapted, audio, listen_options);
    };
    std::optional<DialogueWorld> world;
    if (!options->scene.empty())  // a bad scene is bad input at once
      world = DialogueWorld{read_scene(options->scene), options->scene,
                            read_robot_model(default_robot_urdf())};
    if (!options->speak.empty()) std::filesystem::create_directories(options->speak);
    BehaviorLibrary library(options->library);
    Dialogue dialogue(library, std::move(world));
    Json turns = Json::array();
    std::optional<StreamDialogue> streamed;
    if (stream) streamed.emplace(dialogue, *stream, stream_robot(), options->skeleton);
    const auto say = [&](const std::string& sentence, std::optional<double> t, Json& turn) {
      return streamed && t ? streamed->say(sentence, *t, turn) : dialogue.reply(sentence);
    };
    std::string pending;  // the sentence asked back, waiting for "yes" or "no"
    const auto answer = [&](bool yes, std::optional<double> at, Json& turn) -> std::string {
      if (pending.empty()) return "I did not ask anything.";
      const std::string sentence = std::exchange(pending, "");
      return yes ? say(sentence, at, turn) : "Then please say it again.";
    };
    // A hearing whose runner-up came close is asked back ("Did you say ...?"); "yes" then acts on
    // it, "no" asks for the command again.
    const auto hear = [&](const ListenResult& heard, std::optional<double> at,
                          Json& turn) -> std::string {
      turn["heard"] = heard.understood() ? Json(heard.text) : Json();
      if (!heard.understood()) return "I did not understand: " + heard.reason + ".";
      if (heard.answer) return answer(*heard.answer, at, turn);
      pending.clear();
      if (heard.confirm) {
        pending = heard.text;
        turn["runner_up"] = heard.runner_up;
        return "Did you say \"" + heard.text + "\"?";
      }
      return say(heard.text, at, turn);
    };
    const auto finish_turn = [&](Json& turn, const std::string& said) {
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
        if (turn.contains("seen")) std::cout << turn["seen"].get<std::string>() << "\n";
        std::cout << said << "\n" << std::flush;
      }
    };
    if (!options->audio.empty()) {  // every utterance of the stream is a turn
      std::ifstream file;
      if (options->audio != "-") {
        file.open(options->audio, std::ios::binary);
        if (!file) throw_input_error(options->audio, "", "", "cannot be opened");
      }
      AudioStream audio(options->audio == "-" ? std::cin : file,
                        options->audio == "-" ? "stdin" : options->audio, options->rate);
      Recognizer recognizer(speaker.recognizer);
      listen_live(audio, recognizer, listen_options, {}, [&](const LiveResult& live) {
        Json turn = {{"human", "(speech " + std::to_string(live.start_s) + "-" +
                                   std::to_string(live.end_s) + " s)"}};
        finish_turn(turn, hear(live.result, std::nullopt, turn));
      });
    }
    std::size_t next_cue = 0;
    for (std::string raw; options->audio.empty() &&
                          (stream ? next_cue < cues.size() : bool(std::getline(std::cin, raw)));) {
      std::optional<double> at;
      if (stream) {
        at = cues[next_cue].t;
        raw = cues[next_cue++].text;
      }
      const std::string line = trimmed(raw);
      if (line.empty() || line[0] == '#') continue;
      Json turn = {{"human", line}};
      if (at) turn["t"] = *at;
      std::string said;
      if (is_wav(line)) {
        ListenResult heard;
        try {
          heard = listen_to(line);
        } catch (const InputError& e) {
          heard.reason = e.what();
        }
        said = hear(heard, at, turn);
      } else if (const auto yes = parse_answer(lowercase(line)); yes && !pending.empty()) {
        said = answer(*yes, at, turn);
      } else if (stream) {
        pending.clear();
        said = say(line, at, turn);
      } else {
        pending.clear();
        said = dialogue_turn(dialogue, line);
      }
      finish_turn(turn, said);
    }
    if (options->json) print_json({{"turns", turns}, {"learned", dialogue.learned()}});
  });
}

}  // namespace cogil::cli

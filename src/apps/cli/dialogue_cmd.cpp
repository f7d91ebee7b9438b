// The learning dialogue of Appendix E ("Usage: Learning") in text, one sentence a line on stdin:
//   I will show you how to use the reaching the object behavior
//   That's the first demonstration / I am ready / <demonstration file> / Stop recording  (repeat)
//   That's the end of the demonstrations          -> generalize and store
// Generation commands are answered with the plan's message (with --scene) or the sequence / what
// must be taught. The robot's replies go to stdout, one a line ("--json": one document at EOF).
#include <algorithm>
#include <cctype>
#include <filesystem>

#include "apps/cli/common.h"
#include "apps/teach.h"
#include "core/error.h"
#include "core/files.h"
#include "executive/executive.h"
#include "language/command.h"
#include "planning/behavior_graph.h"
#include "robot/robot_model.h"

namespace cogil::cli {

namespace {

const char* const kOrdinals[] = {
    "first", "second", "third",    "fourth",  "fifth",      "sixth",      "seventh",   "eighth",
    "ninth", "tenth",  "eleventh", "twelfth", "thirteenth", "fourteenth", "fifteenth", "sixteenth"};

// Lower case, curly quotes straightened, punctuation and repeated spaces dropped.
std::string normalized(const std::string& line) {
  std::string in = line, out;
  for (std::size_t p; (p = in.find("\xE2\x80\x99")) != std::string::npos;) in.replace(p, 3, "'");
  for (char c : in) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '\'' || c == '-') {
      out += static_cast<char>(std::tolower(u));
    } else if (!out.empty() && out.back() != ' ') {
      out += ' ';
    }
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}

// "that's the first demonstration" -> "first"; "" when the line is not that sentence.
std::string announced(const std::string& s) {
  for (const char* opening : {"that's the ", "that is the ", "this is the "}) {
    if (!starts_with(s, opening)) continue;
    const std::string rest = s.substr(std::string(opening).size());
    const std::string suffix = " demonstration";
    if (rest.size() > suffix.size() &&
        rest.compare(rest.size() - suffix.size(), suffix.size(), suffix) == 0)
      return rest.substr(0, rest.size() - suffix.size());
  }
  return "";
}

bool is_path(const std::string& line) {
  auto ends = [&](const char* ext) {
    const std::string e(ext);
    return line.size() > e.size() && line.compare(line.size() - e.size(), e.size(), e) == 0;
  };
  return ends(".json") || ends(".csv") || std::filesystem::is_regular_file(line);
}

std::string trimmed(const std::string& line) {
  const auto b = line.find_first_not_of(" \t\r");
  const auto e = line.find_last_not_of(" \t\r");
  return b == std::string::npos ? "" : line.substr(b, e - b + 1);
}

class Dialogue {
 public:
  Dialogue(std::string library, std::string scene)
      : library_(std::move(library)), scene_(std::move(scene)) {}

  std::string reply(const std::string& raw) {
    const std::string line = trimmed(raw);
    const std::string s = normalized(line);
    if (s == "that's the end of the demonstrations" || s == "that is the end of the demonstrations")
      return finish();
    if (const std::string which = announced(s); !which.empty()) {
      if (name_.empty()) return "Tell me first which behavior you will show me.";
      which_ = which;
      return "Show me the " + which_ + " demonstration of '" + name_ +
             "'. Say \"I am ready\" when you start.";
    }
    if (s == "i am ready") {
      if (name_.empty()) return "Tell me first which behavior you will show me.";
      if (which_.empty()) which_ = kOrdinals[std::min<std::size_t>(files_.size(), 15)];
      recording_ = true;
      recorded_ = false;
      return "Recording the " + which_ + " demonstration.";
    }
    if (s == "stop recording") {
      if (!recording_) return "I am not recording.";
      recording_ = false;
      const std::string which = which_;
      which_.clear();
      if (!recorded_) return "I saw no demonstration while recording.";
      const Demonstration& d = files_.back().demonstration;
      char text[160];
      std::snprintf(text, sizeof text,
                    "Stopped recording. The %s demonstration has %zu samples over %.1f s.",
                    which.c_str(), d.samples.size(), d.samples.back().t - d.samples.front().t);
      return text;
    }
    if (is_path(line)) {
      if (!recording_) return "Say \"I am ready\" before you demonstrate.";
      try {
        files_.push_back(read_demonstration_file(line));
        recorded_ = true;
        return "I see the demonstration in " + line + ".";
      } catch (const InputError& e) {
        return std::string("I cannot use that demonstration: ") + e.what();
      }
    }
    try {
      const Command command = parse_command(line);
      if (command.learning) {
        name_ = command.goal;
        files_.clear();
        which_.clear();
        recording_ = false;
        return "I will watch you demonstrate the '" + name_ +
               "' behavior. Tell me which demonstration it is.";
      }
      return answer(command);
    } catch (const InputError& e) {
      return std::string("Sorry, I did not understand: ") + e.what();
    }
  }

  const Json& learned() const { return learned_; }

 private:
  std::string finish() {
    if (name_.empty()) return "You have not told me what you will show me.";
    if (files_.empty()) return "I have seen no demonstration of '" + name_ + "' yet.";
    const std::string name = name_;
    name_.clear();
    recording_ = false;
    try {
      BehaviorLibrary library(library_);
      const Lesson lesson = teach(library, name, files_);
      learned_.push_back(to_json(lesson, true));
      const Behavior& b = lesson.behavior;
      files_.clear();
      return "I learned '" + name + "' from " + std::to_string(lesson.files) +
             " demonstrations: pre-condition " + std::to_string(b.pre) + " (" +
             describe_condition(b.pre) + "), internal constraint " + std::to_string(b.internal) +
             " (" + describe_internal(b.internal) + "), post-result " + std::to_string(b.post) +
             " (" + describe_condition(b.post) + "). It is in my library.";
    } catch (const InputError& e) {
      files_.clear();
      return "I could not learn '" + name + "': " + e.what();
    }
  }

  std::string answer(const Command& command) {
    const BehaviorLibrary library(library_);
    if (!scene_.empty()) {
      const Scene scene = read_scene(scene_);
      const RobotModel robot = read_robot_model(default_robot_urdf());
      return plan_task(library, robot, scene, scene_, command).message;
    }
    const SequenceResult r = find_sequence(BehaviorGraph(library.behaviors()), command.goal);
    if (!r.missing.empty())
      return "I have not learned '" + r.missing.front() + "' yet. Please demonstrate it.";
    if (r.sequence.empty()) return "I cannot build a behavior sequence: " + r.reason + ".";
    std::string seq;
    for (const auto& b : r.sequence) seq += (seq.empty() ? "" : ", ") + b;
    return "I know how: " + seq + ". Give me a scene to plan the motion.";
  }

  std::string library_, scene_;
  std::string name_, which_;
  bool recording_ = false, recorded_ = false;
  std::vector<DemonstrationFile> files_;
  Json learned_ = Json::array();
};

}  // namespace

void add_dialogue_command(CLI::App& app) {
  struct Options {
    std::string library, scene;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "dialogue", "Appendix E's learning dialogue, one sentence a line on stdin");
  cmd->add_option("--library", options->library, "The library file (SQLite)")->required();
  cmd->add_option("--scene", options->scene, "A scene file: generation commands are planned in it");
  cmd->add_flag("--json", options->json, "Print one JSON document at the end");
  cmd->callback([options] {
    if (!options->scene.empty()) read_scene(options->scene);  // a bad scene is bad input at once
    Dialogue dialogue(options->library, options->scene);
    Json turns = Json::array();
    for (std::string line; std::getline(std::cin, line);) {
      if (trimmed(line).empty() || trimmed(line)[0] == '#') continue;
      const std::string said = dialogue.reply(line);
      turns.push_back({{"human", trimmed(line)}, {"robot", said}});
      if (!options->json) std::cout << said << "\n" << std::flush;
    }
    if (options->json) print_json({{"turns", turns}, {"learned", dialogue.learned()}});
  });
}

}  // namespace cogil::cli

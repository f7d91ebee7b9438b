#include "server/actions.h"

#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>

#include "core/error.h"
#include "core/files.h"
#include "execution/calibration.h"
#include "execution/execution_report.h"
#include "language/command.h"
#include "memory/behavior_report.h"
#include "perception/skeleton.h"
#include "server/robot_view.h"
#include "teaching/stream_dialogue.h"
#include "teaching/teach.h"

namespace cogil {

namespace {

std::mutex library_writes;  // one writer at a time; readers open the library afresh

void tell(StatusEvents* events, const std::string& task, const std::string& stage,
          const std::string& detail) {
  if (events) events->publish(task, stage, detail);
}

const std::string& required(const Params& params, const std::string& where,
                            const std::string& field) {
  const auto it = params.find(field);
  if (it == params.end() || it->second.empty()) throw_input_error(where, field, "", "is missing");
  return it->second;
}

std::string optional(const Params& params, const std::string& field, const std::string& fallback) {
  const auto it = params.find(field);
  return it == params.end() || it->second.empty() ? fallback : it->second;
}

int integer(const Params& params, const std::string& where, const std::string& field) {
  const std::string& text = required(params, where, field);
  std::size_t used = 0;
  int value = 0;
  try {
    value = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size()) throw_input_error(where, field, text, "is not an integer");
  return value;
}

// A folder of its own for one upload, removed with it.
struct UploadDir {
  std::string path;
  UploadDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "cogil_upload_XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("teach: no temporary folder");
    path = pattern;
  }
  ~UploadDir() { std::filesystem::remove_all(path); }
};

std::string upload_name(const Upload& u, std::size_t i) {
  std::string name = std::filesystem::path(u.filename).filename().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-') c = '_';
  if (name.empty() || name.front() == '.') name = "demonstration_" + std::to_string(i) + ".json";
  return name;
}

// The error line names the uploaded file, not the folder it was written to.
std::string without_folder(std::string text, const std::string& folder) {
  const std::string prefix = folder + "/";
  for (std::size_t at; (at = text.find(prefix)) != std::string::npos;)
    text.erase(at, prefix.size());
  return text;
}

Json library_document(const BehaviorLibrary& library, const std::string& file) {
  return {{"library", file}, {"behaviors", behaviors_json(library.behaviors())}};
}

}  // namespace

Reply json_reply(const Json& j, int status) {
  return {status, "application/json", j.dump(-1, ' ', false, Json::error_handler_t::replace)};
}

RobotModel dashboard_robot(const DashboardOptions& o) {
  return read_robot_model(o.robot.empty() ? default_robot_urdf() : o.robot);
}

Plan plan_command(const DashboardOptions& o, const std::string& command, StatusEvents* events,
                  bool rehearse_every_arm) {
  tell(events, "command", "parsing", command);
  const Command parsed = parse_command(command);
  const Scene scene = read_scene(o.scene);
  PlanOptions options;
  options.rehearse_every_arm = rehearse_every_arm;
  options.on_stage = [events](const std::string& stage, const std::string& detail) {
    tell(events, "command", stage, detail);
  };
  const Plan plan =
      plan_task(BehaviorLibrary(o.library), dashboard_robot(o), scene, o.scene, parsed, options);
  tell(events, "command", "decision", std::string(to_string(plan.decision)) + ": " + plan.message);
  return plan;
}

Reply execute_action(const DashboardOptions& o, const Params& params, StatusEvents* events) {
  const std::string& command = required(params, "/api/execute", "command");
  const std::string arm = optional(params, "arm", "");
  if (!arm.empty() && !arm_from_string(arm))
    throw_input_error("/api/execute", "arm", arm, "is not right or left");
  ExecutionOptions body = body_error_options(optional(params, "body_error", "none"));
  const bool trajectory = optional(params, "trajectory", "0") == "1";
  const Plan plan = plan_command(o, command, events, !arm.empty());
  body.on_progress = [events](double t, double end) {
    char text[64];
    std::snprintf(text, sizeof text, "%.2f of %.2f s", t, end);
    tell(events, "command", "execution", text);
  };
  const Scene scene = read_scene(o.scene);
  const RobotModel robot = dashboard_robot(o);
  ExecutionReport run = execute_report(robot, scene, plan, arm, body, {o.library, o.scene});
  tell(events, "command", "executed",
       run.executed ? (run.result.success ? "success" : "failure") : "nothing executed");
  if (trajectory) {
    if (run.executed) run.document["execution"]["trajectory"] = to_json(run.result)["trajectory"];
    run.document["scene"] = to_json(scene);
    run.document["rehearsal"] = rehearsal_views(plan, robot);
    run.document["hand_paths"] = hand_paths(plan);
  }
  return json_reply(run.document);
}

Reply teach_action(const DashboardOptions& o, const std::string& behavior,
                   const std::vector<Upload>& uploads, StatusEvents* events) {
  if (behavior.empty()) throw_input_error("/api/teach", "behavior", "", "is missing");
  if (uploads.empty()) throw_input_error("/api/teach", "demonstrations", "", "are missing");
  tell(events, "teaching", "recording", std::to_string(uploads.size()) + " demonstration file(s)");
  const UploadDir dir;
  std::vector<DemonstrationFile> files;
  try {  // every file is read and validated before the library is opened: bad input writes nothing
    std::vector<std::string> paths;
    for (std::size_t i = 0; i < uploads.size(); ++i) {
      paths.push_back(dir.path + "/" + upload_name(uploads[i], i));
      std::ofstream(paths.back(), std::ios::binary) << uploads[i].content;
    }
    for (const std::string& path : paths)
      if (path.size() < 4 || path.substr(path.size() - 4) != ".csv")
        files.push_back(read_demonstration_file(path));
    for (const std::string& path : paths)
      if (path.size() >= 4 && path.substr(path.size() - 4) == ".csv")
        files.push_back(read_demonstration_file(path));
  } catch (const InputError& e) {
    throw InputError(without_folder(e.what(), dir.path));
  }
  tell(events, "teaching", "generalizing", behavior);
  const std::lock_guard lock(library_writes);
  BehaviorLibrary library(o.library);
  Lesson lesson;
  try {
    lesson = teach(library, behavior, files);
  } catch (const InputError& e) {
    throw InputError(without_folder(e.what(), dir.path));
  }
  Json report = to_json(lesson, true);
  std::ostringstream features;
  features << lesson.behavior.name << " " << lesson.features;
  tell(events, "teaching", "stored", features.str());
  return json_reply(report);
}

Reply dialogue_action(const DashboardOptions& o, const Params& params,
                      const std::vector<Upload>& uploads, StatusEvents* events) {
  const std::string where = "/api/dialogue";
  const std::string& cue_text = required(params, where, "cues");
  const std::string arm = optional(params, "arm", "right");
  if (!arm_from_string(arm)) throw_input_error(where, "arm", arm, "is not right or left");
  if (uploads.size() != 1)
    throw_input_error(where, "skeleton", std::to_string(uploads.size()) + " files",
                      "is not one skeleton stream (Kinect CSV, Azure Kinect JSON or BVH)");
  const UploadDir dir;
  const std::string stream_file = upload_name(uploads[0], 0);
  AcquireInputs stream;
  std::vector<TimedLine> cues;
  try {  // the stream and the cues are read before the library is opened: bad input writes nothing
    std::ofstream(dir.path + "/" + stream_file, std::ios::binary) << uploads[0].content;
    std::ofstream(dir.path + "/cues.txt", std::ios::binary) << cue_text;
    stream.stream = read_skeleton(dir.path + "/" + stream_file, {*arm_from_string(arm), 0});
    cues = read_timed_lines(dir.path + "/cues.txt");
  } catch (const InputError& e) {
    throw InputError(without_folder(e.what(), dir.path));
  }
  const Scene scene = read_scene(o.scene);
  stream.scene = scene;
  const RobotModel robot = dashboard_robot(o);
  tell(events, "teaching", "recording", stream_file + ": " + std::to_string(cues.size()) + " cues");
  const std::lock_guard lock(library_writes);
  BehaviorLibrary library(o.library);
  Dialogue dialogue(library, DialogueWorld{scene, o.scene, robot});
  StreamDialogue streamed(dialogue, stream, robot, stream_file);
  Json turns = Json::array();
  for (const TimedLine& cue : cues) {
    Json turn = {{"t", cue.t}, {"human", cue.text}};
    turn["robot"] = streamed.say(cue.text, cue.t, turn);
    if (turn.contains("seen"))
      tell(events, "teaching", "recorded", turn["seen"].get<std::string>());
    tell(events, "teaching", "dialogue", turn["robot"].get<std::string>());
    turns.push_back(std::move(turn));
  }
  for (const Json& lesson : dialogue.learned())
    tell(events, "teaching", "stored", lesson.value("behavior", ""));
  return json_reply({{"turns", turns}, {"learned", dialogue.learned()}});
}

Reply add_behavior_action(const DashboardOptions& o, const Params& params) {
  Behavior b;
  b.name = required(params, "/api/library/add", "name");
  const std::string where = o.library + ": behavior '" + b.name + "'";
  b.pre = parse_condition(integer(params, where, "pre"), where, "pre");
  b.internal = parse_internal(integer(params, where, "internal"), where, "internal");
  b.post = parse_condition(integer(params, where, "post"), where, "post");
  b.source = "manual";
  const std::lock_guard lock(library_writes);
  BehaviorLibrary library(o.library);
  const Json added = to_json(library.store(b));
  Json report = library_document(library, o.library);
  report["added"] = added;
  return json_reply(report);
}

Reply remove_behavior_action(const DashboardOptions& o, const Params& params) {
  const std::string& name = required(params, "/api/library/remove", "name");
  const std::lock_guard lock(library_writes);
  BehaviorLibrary library(o.library);
  if (!library.remove(name))
    throw_input_error(o.library, "name", "'" + name + "'", "is not in the library");
  Json report = library_document(library, o.library);
  report["removed"] = name;
  return json_reply(report);
}

}  // namespace cogil

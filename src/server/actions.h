// server: acting from the page. Planning and executing a command, teaching a behavior from
// uploaded demonstration files, adding or removing a behavior by hand: each through the same
// library code as the command line (cogil plan / execute / teach / library), with the same
// validation and error lines; each stage is published to the live status (server/events.h).
// Bad input is 400 with {"error": line} and writes nothing.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "executive/executive.h"
#include "server/dashboard.h"
#include "server/events.h"

namespace cogil {

using Params = std::map<std::string, std::string>;

// A JSON reply. Text from a request (a command) may be any bytes: invalid UTF-8 is replaced.
Reply json_reply(const Json& j, int status = 200);

// The robot the dashboard serves: options.robot, or the bundled ISAC model.
RobotModel dashboard_robot(const DashboardOptions& options);

// Parses and plans `command` (stages parsing, sequencing, generation, rehearsal per arm,
// decision). `events` may be null. InputError for bad input.
Plan plan_command(const DashboardOptions& options, const std::string& command, StatusEvents* events,
                  bool rehearse_every_arm = false);

// POST /api/execute {command, arm?, body_error?, trajectory?}: the `cogil execute --json`
// document (plus, with trajectory=1, "execution.trajectory", "scene", "rehearsal" and
// "hand_paths", as /api/plan gives them).
Reply execute_action(const DashboardOptions& options, const Params& params, StatusEvents* events);

// POST /api/teach (multipart: behavior, demonstrations...): `cogil teach --json`'s document.
Reply teach_action(const DashboardOptions& options, const std::string& behavior,
                   const std::vector<Upload>& files, StatusEvents* events);

// POST /api/dialogue (multipart: cues, arm?, one skeleton stream): Appendix E's learning
// dialogue with the teacher's side from the stream and the timed cues (teaching/stream_dialogue.h)
// in the dashboard's scene, as `cogil dialogue --skeleton --cues --json` runs it: {"turns",
// "learned"}. Each turn's answer goes to the live status.
Reply dialogue_action(const DashboardOptions& options, const Params& params,
                      const std::vector<Upload>& uploads, StatusEvents* events);

// POST /api/library/add {name, pre, internal, post} and /api/library/remove {name}:
// `cogil library --json`'s document with "added" or "removed".
Reply add_behavior_action(const DashboardOptions& options, const Params& params);
Reply remove_behavior_action(const DashboardOptions& options, const Params& params);

}  // namespace cogil

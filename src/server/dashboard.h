// server: the dashboard (the GUI of Fig. 51: the robot's status, the behavior library, the behavior
// graph, the IRS view) as a web page and a JSON API over HTTP (cpp-httplib), on loopback unless
// asked otherwise. Every request reads the library and the scene files afresh, so what another
// `cogil` command stored shows at the next request.
#pragma once

#include <atomic>
#include <map>
#include <string>
#include <vector>

#include "core/json_field.h"
#include "server/limits.h"

namespace cogil {

struct DashboardOptions {
  std::string library;  // SQLite behavior library
  std::string scene;    // scene JSON
  std::string robot;    // URDF or robot description; empty: the bundled ISAC model
  std::string modules;  // the installed browser modules (web_modules.h); empty: the build's
  std::string figures;  // the folder of the experiments' figures (figures.h); empty: none
  ServerLimits limits;  // what clients may send (server/limits.h)
};

struct Reply {
  int status = 200;
  std::string type = "application/json";
  std::string body;
};

// GET /                      the page
//     /api/status            {"library", "scene", "behaviors", "robot"}
//     /api/library           {"behaviors": [...]} as `cogil library --json`
//     /api/graph             {"nodes", "edges"} as `cogil graph --json`
//     /api/scene             the scene file
//     /api/plan?command=...  CONTRACT.md's plan document, plus "scene", each arm's "hand path"
//                            and "rehearsal" (robot_view.h: each arm's motion joint by joint)
//     /api/view.png          the camera's view of the scene (perception/render.h)
//     /api/robot             robot_view.h's robot_json; /api/robot.urdf the URDF it was read from
//     /view3d.js             the 3-D view (assets/view3d.js); /modules/... three.js, urdf-loader
//     /api/figures, /figures/<file>  the experiments' figures (figures.h)
//     /api/events            the live status as server-sent events (serve_dashboard only)
// Bad input (a command the grammar does not parse, a broken file) is 400 with {"error": line};
// an unknown path 404. `events` (may be null) is told the stages of a plan.
class StatusEvents;
Reply dashboard_get(const DashboardOptions& options, const std::string& path,
                    const std::map<std::string, std::string>& query,
                    StatusEvents* events = nullptr);

// One uploaded file.
struct Upload {
  std::string filename;  // as the browser names it; only its last part is used
  std::string content;
};

// POST /api/execute, /api/teach (multipart `uploads`), /api/library/add, /api/library/remove:
// server/actions.h. Bad input 400, an unknown path 404.
Reply dashboard_post(const DashboardOptions& options, const std::string& path,
                     const std::map<std::string, std::string>& params,
                     const std::vector<Upload>& uploads, StatusEvents* events = nullptr);

// Serves until `stop` turns true (checked about every 100 ms) or forever when null. Binds
// host:port (port 0: any free one, written to `bound_port`); false when the address cannot be
// bound.
bool serve_dashboard(const DashboardOptions& options, const std::string& host, int port,
                     std::atomic<bool>* stop = nullptr, std::atomic<int>* bound_port = nullptr);

}  // namespace cogil

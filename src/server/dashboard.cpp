#include "server/dashboard.h"

#include <chrono>
#include <opencv2/imgcodecs.hpp>

#include "core/error.h"
#include "core/files.h"
#include "core/read_file.h"
#include "executive/plan_report.h"
#include "memory/behavior_report.h"
#include "perception/render.h"
#include "planning/graph_report.h"
#include "server/actions.h"
#include "server/dashboard_page.h"
#include "server/figures.h"
#include "server/robot_view.h"
#include "server/web_modules.h"

namespace cogil {

namespace {

Reply plan_reply(const DashboardOptions& o, const std::string& command, StatusEvents* events) {
  const Plan plan = plan_command(o, command, events);
  Json j = plan_json(plan);
  j["scene"] = to_json(read_scene(o.scene));
  j["hand_paths"] = hand_paths(plan);  // the IRS view
  j["rehearsal"] = rehearsal_views(plan, dashboard_robot(o));
  return json_reply(j);
}

// ?max_edges=N: a graph with more edges keeps its nodes and says how many edges it has
// ("edge_count", "truncated"), for a page that cannot draw them all.
Reply graph_reply(const DashboardOptions& o, const std::map<std::string, std::string>& query) {
  const BehaviorGraph graph(BehaviorLibrary(o.library).behaviors());
  const auto edges = graph.edges();
  const auto max = query.find("max_edges");
  if (max != query.end()) {
    const long limit = std::strtol(max->second.c_str(), nullptr, 10);
    if (limit >= 0 && edges.size() > static_cast<std::size_t>(limit)) {
      Json j = {{"nodes", Json::array()}, {"edges", Json::array()}};
      for (const GraphNode& b : graph.nodes()) j["nodes"].push_back(b.name);
      j["edge_count"] = edges.size();
      j["truncated"] = true;
      return json_reply(j);
    }
  }
  return json_reply(graph_json(graph));
}

Reply urdf_reply(const DashboardOptions& o) {
  return {200, "application/xml", file_contents(dashboard_robot(o).urdf()).value_or("")};
}

}  // namespace

Reply dashboard_get(const DashboardOptions& o, const std::string& path,
                    const std::map<std::string, std::string>& query, StatusEvents* events) {
  try {
    if (path == "/") return {200, "text/html; charset=utf-8", dashboard_page()};
    if (path == "/view3d.js") return {200, "text/javascript; charset=utf-8", dashboard_view3d()};
    if (path.rfind("/modules/", 0) == 0)
      return web_module(o.modules.empty() ? default_web_modules() : o.modules, path.substr(9));
    if (path == "/api/status") {
      return json_reply({{"library", o.library},
                         {"scene", o.scene},
                         {"behaviors", BehaviorLibrary(o.library).behaviors().size()},
                         {"robot", dashboard_robot(o).name()}});
    }
    if (path == "/api/library")
      return json_reply({{"behaviors", behaviors_json(BehaviorLibrary(o.library).behaviors())}});
    if (path == "/api/graph") return graph_reply(o, query);
    if (path == "/api/scene") return json_reply(to_json(read_scene(o.scene)));
    if (path == "/api/figures") return figure_list(o.figures);
    if (path.rfind("/figures/", 0) == 0) return figure_file(o.figures, path.substr(9));
    if (path == "/api/robot") return json_reply(robot_json(dashboard_robot(o)));
    if (path == "/api/robot.urdf") return urdf_reply(o);
    if (path == "/api/plan") {
      const auto command = query.find("command");
      if (command == query.end() || command->second.empty())
        throw_input_error("/api/plan", "command", "", "is missing");
      return plan_reply(o, command->second, events);
    }
    if (path == "/api/view.png") {
      std::vector<uchar> png;
      cv::imencode(".png", render(read_scene(o.scene), default_camera()).rgb, png);
      return {200, "image/png", std::string(png.begin(), png.end())};
    }
    return json_reply({{"error", "no such page: " + path}}, 404);
  } catch (const InputError& e) {
    return json_reply({{"error", e.what()}}, 400);
  }
}

Reply dashboard_post(const DashboardOptions& o, const std::string& path,
                     const std::map<std::string, std::string>& params,
                     const std::vector<Upload>& uploads, StatusEvents* events) {
  try {
    if (path == "/api/execute") return execute_action(o, params, events);
    if (path == "/api/teach") {
      const auto behavior = params.find("behavior");
      return teach_action(o, behavior == params.end() ? "" : behavior->second, uploads, events);
    }
    if (path == "/api/dialogue") return dialogue_action(o, params, uploads, events);
    if (path == "/api/library/add") return add_behavior_action(o, params);
    if (path == "/api/library/remove") return remove_behavior_action(o, params);
    return json_reply({{"error", "no such action: " + path}}, 404);
  } catch (const InputError& e) {
    return json_reply({{"error", e.what()}}, 400);
  }
}

}  // namespace cogil

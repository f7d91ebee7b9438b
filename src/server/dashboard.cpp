#include "server/dashboard.h"

#include <httplib.h>

#include <chrono>
#include <opencv2/imgcodecs.hpp>
#include <thread>

#include "core/error.h"
#include "core/files.h"
#include "executive/plan_report.h"
#include "language/command.h"
#include "memory/behavior_report.h"
#include "perception/render.h"
#include "planning/graph_report.h"
#include "server/dashboard_page.h"

namespace cogil {

namespace {

// Text from a request (a command) may be any bytes: invalid UTF-8 is replaced, not thrown on.
Reply json_reply(const Json& j, int status = 200) {
  return {status, "application/json", j.dump(-1, ' ', false, Json::error_handler_t::replace)};
}

RobotModel robot_of(const DashboardOptions& o) {
  return read_robot_model(o.robot.empty() ? default_robot_urdf() : o.robot);
}

Reply plan_reply(const DashboardOptions& o, const std::string& command) {
  const Scene scene = read_scene(o.scene);
  const Plan plan =
      plan_task(BehaviorLibrary(o.library), robot_of(o), scene, o.scene, parse_command(command));
  Json j = plan_json(plan);
  j["scene"] = to_json(scene);
  j["hand_paths"] = Json::object();  // the IRS view: each rehearsed arm's generated hand path
  for (const Attempt& a : plan.attempts) {
    Json path = Json::array();
    for (const BehaviorMotion& m : a.motion)
      for (const Vec3& p : m.trajectory.points) path.push_back({p.x(), p.y(), p.z()});
    j["hand_paths"][to_string(a.arm)] = std::move(path);
  }
  return json_reply(j);
}

}  // namespace

Reply dashboard_get(const DashboardOptions& o, const std::string& path,
                    const std::map<std::string, std::string>& query) {
  try {
    if (path == "/") return {200, "text/html; charset=utf-8", dashboard_page()};
    if (path == "/api/status") {
      return json_reply({{"library", o.library},
                         {"scene", o.scene},
                         {"behaviors", BehaviorLibrary(o.library).behaviors().size()},
                         {"robot", robot_of(o).name()}});
    }
    if (path == "/api/library")
      return json_reply({{"behaviors", behaviors_json(BehaviorLibrary(o.library).behaviors())}});
    if (path == "/api/graph")
      return json_reply(graph_json(BehaviorGraph(BehaviorLibrary(o.library).behaviors())));
    if (path == "/api/scene") return json_reply(to_json(read_scene(o.scene)));
    if (path == "/api/plan") {
      const auto command = query.find("command");
      if (command == query.end() || command->second.empty())
        throw_input_error("/api/plan", "command", "", "is missing");
      return plan_reply(o, command->second);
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

bool serve_dashboard(const DashboardOptions& options, const std::string& host, int port,
                     std::atomic<bool>* stop, std::atomic<int>* bound_port) {
  httplib::Server server;
  apply_limits(server, options.limits);
  server.Get(R"(/.*)", [&options](const httplib::Request& request, httplib::Response& response) {
    std::map<std::string, std::string> query(request.params.begin(), request.params.end());
    const Reply r = dashboard_get(options, request.path, query);
    response.status = r.status;
    response.set_content(r.body, r.type.c_str());
  });
  int bound = port;
  if (port == 0)
    bound = server.bind_to_any_port(host);
  else if (!server.bind_to_port(host, port))
    bound = -1;
  if (bound < 0) return false;
  if (bound_port) *bound_port = bound;
  std::thread watcher;
  if (stop) {
    watcher = std::thread([&] {
      while (!*stop) std::this_thread::sleep_for(std::chrono::milliseconds(100));
      server.stop();
    });
  }
  const bool ok = server.listen_after_bind();
  if (watcher.joinable()) {
    *stop = true;
    watcher.join();
  }
  return ok;
}

}  // namespace cogil

// server: cogil serve's HTTP side (cpp-httplib): the routes of dashboard.h and the live status.
#include <chrono>
#include <thread>

#include "server/dashboard.h"
#include "server/events.h"
// Last: its <resolv.h> defines `_res`, a name Eigen's headers use.
#include <httplib.h>

namespace cogil {

namespace {

// cpp-httplib 0.11 compresses text/*, application/json, application/javascript and image/svg+xml
// with brotli at its highest quality whenever the client accepts br: 40 ms for the 15 kB page and
// 6 s for three.js's 1.5 MB core, which made the dashboard interactive only after 10 s. It
// matches the media type whole, so the same type with a charset parameter goes uncompressed
// (the page itself, text/html, is still compressed).
std::string uncompressed_type(const std::string& type) {
  if (type.rfind("text/javascript", 0) == 0) return "application/javascript; charset=utf-8";
  if (type == "application/json" || type == "image/svg+xml") return type + "; charset=utf-8";
  return type;
}

void send(const Reply& r, httplib::Response& response) {
  response.status = r.status;
  response.set_content(r.body, uncompressed_type(r.type).c_str());
}

// GET /api/events: every stage published after the subscription (or after ?after=ID), as
// server-sent events; a comment line first, so a subscriber knows it is listening.
void stream_events(StatusEvents& events, const httplib::Request& request,
                   httplib::Response& response) {
  std::uint64_t after = events.last_id();
  if (request.has_param("after"))
    after = std::strtoull(request.get_param_value("after").c_str(), nullptr, 10);
  response.set_header("Cache-Control", "no-cache");
  auto greeted = std::make_shared<bool>(false);
  response.set_chunked_content_provider(
      "text/event-stream", [&events, after, greeted](std::size_t, httplib::DataSink& sink) mutable {
        if (!*greeted) {
          *greeted = true;
          const std::string hello = ": listening\n\n";
          return sink.write(hello.data(), hello.size());
        }
        const std::vector<StatusEvent> news = events.since(after, 500);
        if (events.closed()) {
          sink.done();
          return true;
        }
        std::string text = news.empty() ? std::string(": waiting\n\n") : std::string();
        for (const StatusEvent& e : news) {
          text += sse_text(e);
          after = e.id;
        }
        return sink.write(text.data(), text.size());
      });
}

std::map<std::string, std::string> params_of(const httplib::Request& request) {
  std::map<std::string, std::string> params(request.params.begin(), request.params.end());
  for (const auto& [name, part] : request.files)
    if (part.filename.empty()) params[name] = part.content;
  return params;
}

std::vector<Upload> uploads_of(const httplib::Request& request) {
  std::vector<Upload> uploads;
  for (const auto& [name, part] : request.files)
    if (!part.filename.empty()) uploads.push_back({part.filename, part.content});
  return uploads;
}

}  // namespace

bool serve_dashboard(const DashboardOptions& options, const std::string& host, int port,
                     std::atomic<bool>* stop, std::atomic<int>* bound_port) {
  httplib::Server server;
  apply_limits(server, options.limits);
  StatusEvents events;
  server.Get("/api/events",
             [&events](const httplib::Request& request, httplib::Response& response) {
               stream_events(events, request, response);
             });
  server.Get(R"(/.*)", [&](const httplib::Request& request, httplib::Response& response) {
    std::map<std::string, std::string> query(request.params.begin(), request.params.end());
    send(dashboard_get(options, request.path, query, &events), response);
  });
  server.Post(R"(/api/.*)", [&](const httplib::Request& request, httplib::Response& response) {
    send(dashboard_post(options, request.path, params_of(request), uploads_of(request), &events),
         response);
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
      events.close();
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

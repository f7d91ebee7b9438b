#include "server/limits.h"

#include <httplib.h>

#include <exception>
#include <nlohmann/json.hpp>

namespace cogil {

void apply_limits(httplib::Server& server, const ServerLimits& limits) {
  server.set_payload_max_length(limits.max_body);
  server.set_read_timeout(limits.read_timeout_s, 0);
  server.set_write_timeout(limits.write_timeout_s, 0);
  server.set_keep_alive_timeout(limits.keep_alive_s);
  const int threads = limits.threads;
  server.new_task_queue = [threads] {
    return new httplib::ThreadPool(static_cast<std::size_t>(threads));
  };
  server.set_exception_handler(
      [](const httplib::Request&, httplib::Response& response, std::exception_ptr error) {
        std::string what = "internal error";
        try {
          std::rethrow_exception(error);
        } catch (const std::exception& e) {
          what += std::string(": ") + e.what();
        } catch (...) {
        }
        response.status = 500;
        response.set_content(nlohmann::json{{"error", what}}.dump(
                                 -1, ' ', false, nlohmann::json::error_handler_t::replace),
                             "application/json");
      });
}

}  // namespace cogil

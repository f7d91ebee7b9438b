// server: what the dashboard bears from its clients (issue 17). Every limit gives the client a
// clear 4xx (or closes a connection that stalls) and leaves the server serving the others.
#pragma once

#include <cstddef>

namespace httplib {
class Server;
}

namespace cogil {

struct ServerLimits {
  std::size_t max_body = 16 << 20;  // bytes of a request body (a teach upload); more is 413
  int read_timeout_s = 5;           // a client that stalls mid-request this long is disconnected
  int write_timeout_s = 5;          // a client that stops reading its answer this long, too
  int keep_alive_s = 5;             // an idle kept-alive connection is closed after this
  int threads = 16;  // requests served at once (cpp-httplib's pool); more wait their turn
};

// Applies the limits, and answers a handler's unexpected exception with a 500 JSON error instead
// of dropping the connection. Requests over cpp-httplib's own bounds (8 KiB request line or
// header) are 414 / 431 / 400, which it answers itself.
void apply_limits(httplib::Server& server, const ServerLimits& limits);

}  // namespace cogil

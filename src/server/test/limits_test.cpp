// The dashboard against bad requests and slow clients, over real HTTP on loopback: an oversized
// body, an overlong request line, malformed queries and path traversal each get a clear 4xx, a
// client that stalls is disconnected, and the server keeps serving everyone else.
// Eigen (through the dashboard's headers) before httplib.h, whose macros break it.
#include "running_dashboard.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <httplib.h>

#include <chrono>
#include <thread>

namespace cogil {
namespace {

using Clock = std::chrono::steady_clock;

int connect_to(int port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    close(fd);
    return -1;
  }
  return fd;
}

// What the server sends until it closes the connection or `timeout` passes.
std::string receive(int fd, std::chrono::milliseconds timeout) {
  std::string got;
  const auto end = Clock::now() + timeout;
  char buffer[4096];
  while (Clock::now() < end) {
    pollfd p{fd, POLLIN, 0};
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - Clock::now());
    if (poll(&p, 1, static_cast<int>(std::max<long>(1, left.count()))) <= 0) continue;
    const ssize_t n = recv(fd, buffer, sizeof buffer, 0);
    if (n <= 0) break;
    got.append(buffer, static_cast<std::size_t>(n));
  }
  return got;
}

// A raw request, exactly as written (no client library normalising the path); the status code
// of the answer, or 0 when none came.
int raw_status(int port, const std::string& request, std::string* body = nullptr) {
  const int fd = connect_to(port);
  if (fd < 0) return -1;
  send(fd, request.data(), request.size(), MSG_NOSIGNAL);
  const std::string answer = receive(fd, std::chrono::milliseconds(3000));
  close(fd);
  if (body) *body = answer;
  if (answer.rfind("HTTP/1.1 ", 0) != 0) return 0;
  return std::stoi(answer.substr(9, 3));
}

std::string get(const std::string& target) {
  return "GET " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n";
}

void expect_still_serving(const test::RunningDashboard& d) {
  httplib::Client client("127.0.0.1", d.port());
  const auto r = client.Get("/api/status");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(Json::parse(r->body)["library"], d.options().library);
}

TEST(DashboardLimits, AnOversizedBodyIs413) {
  const test::RunningDashboard d("limits_body");
  httplib::Client client("127.0.0.1", d.port());
  const std::string big(ServerLimits{}.max_body + 1, 'x');
  const auto r = client.Post("/api/plan", big, "text/plain");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 413);
  expect_still_serving(d);
}

TEST(DashboardLimits, AnOverlongRequestLineIs4xx) {
  const test::RunningDashboard d("limits_uri");
  const int status = raw_status(d.port(), get("/api/plan?command=" + std::string(20000, 'a')));
  EXPECT_GE(status, 400);
  EXPECT_LT(status, 500);
  const int header = raw_status(
      d.port(), "GET /api/status HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Big: " + std::string(20000, 'b') +
                    "\r\nConnection: close\r\n\r\n");
  EXPECT_GE(header, 400);
  EXPECT_LT(header, 500);
  expect_still_serving(d);
}

TEST(DashboardLimits, MalformedQueriesAre400WithAJsonError) {
  const test::RunningDashboard d("limits_query");
  for (const char* target :
       {"/api/plan?command=%ZZ%", "/api/plan?command=%FF%FE%80", "/api/plan?&&==&command",
        "/api/plan?command=", "/api/plan?=push", "/api/plan?command=%%%%%%"}) {
    std::string answer;
    const int status = raw_status(d.port(), get(target), &answer);
    EXPECT_EQ(status, 400) << target << "\n" << answer;
    const std::size_t body = answer.find("\r\n\r\n");
    ASSERT_NE(body, std::string::npos) << target;
    const Json j = Json::parse(answer.substr(body + 4), nullptr, false);
    ASSERT_FALSE(j.is_discarded()) << target << ": " << answer;
    EXPECT_FALSE(j["error"].get<std::string>().empty()) << target;
  }
  expect_still_serving(d);
}

TEST(DashboardLimits, PathTraversalNeverReachesAFile) {
  const test::RunningDashboard d("limits_traversal");
  for (const char* target : {"/../../../../etc/passwd", "/%2e%2e/%2e%2e/%2e%2e/etc/passwd",
                             "/..%2f..%2f..%2fetc%2fpasswd", "/api/../../../etc/passwd",
                             "//etc/passwd", "/assets/../../CMakeLists.txt", "/..\\..\\etc\\passwd",
                             "/api/scene/../../../etc/hostname", "/.%00./etc/passwd"}) {
    std::string answer;
    const int status = raw_status(d.port(), get(target), &answer);
    EXPECT_GE(status, 400) << target;
    EXPECT_LT(status, 500) << target;
    EXPECT_EQ(answer.find("root:"), std::string::npos) << target;
    EXPECT_EQ(answer.find("cmake_minimum_required"), std::string::npos) << target;
  }
  expect_still_serving(d);
}

// More stalled clients than the server has threads: each is disconnected after the read
// timeout, and a client that behaves is answered meanwhile or soon after.
TEST(DashboardLimits, SlowClientsAreDisconnectedAndOthersServed) {
  ServerLimits limits;
  limits.read_timeout_s = 1;
  limits.keep_alive_s = 1;  // cpp-httplib waits this long for a request line too
  limits.threads = 4;
  const test::RunningDashboard d("limits_slow", limits);
  std::vector<int> stalled;
  for (int i = 0; i < 6; ++i) {
    const int fd = connect_to(d.port());
    ASSERT_GE(fd, 0);
    const std::string part =
        i % 2 == 0 ? std::string("GET /api/status HTTP/1.1\r\nHo")
                   : std::string("POST /api/plan HTTP/1.1\r\nContent-Length: 100\r\n\r\nabc");
    send(fd, part.data(), part.size(), MSG_NOSIGNAL);
    stalled.push_back(fd);
  }
  const auto start = Clock::now();
  expect_still_serving(d);
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), 4.0);
  for (int fd : stalled) {
    // The server closes each within the timeout and a margin (maybe after a 4xx).
    const auto asked = Clock::now();
    const std::string answer = receive(fd, std::chrono::milliseconds(5000));
    EXPECT_LT(std::chrono::duration<double>(Clock::now() - asked).count(), 4.5);
    if (!answer.empty()) {
      EXPECT_EQ(answer.rfind("HTTP/1.1 4", 0), 0u) << answer;
    }
    close(fd);
  }
  expect_still_serving(d);
}

}  // namespace
}  // namespace cogil

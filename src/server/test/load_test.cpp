// The dashboard under load on loopback: 8 clients send 2000 /api/plan requests between them;
// every answer is the plan the dashboard gives one request alone, and the server's memory stays
// flat (the benchmark bench/load_bench.cpp reports throughput and latency).
// Eigen (through the dashboard's headers) before httplib.h, whose macros break it.
#include "running_dashboard.h"

#include <gtest/gtest.h>
#include <httplib.h>

#include <fstream>
#include <thread>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
#define COGIL_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define COGIL_ASAN 1
#endif
#endif

namespace cogil {
namespace {

long resident_kib() {
  std::ifstream in("/proc/self/status");
  std::string key;
  long value = 0;
  while (in >> key) {
    if (key == "VmRSS:") {
      in >> value;
      return value;
    }
    in.ignore(1 << 12, '\n');
  }
  return -1;
}

// The answer without what may differ between equal plans (none known: compared whole).
Json comparable(const std::string& body) {
  return Json::parse(body);
}

TEST(DashboardLoad, EightClientsTwoThousandPlansEveryAnswerCorrect) {
  const test::RunningDashboard dashboard("load");
  const std::map<std::string, std::string> right = {{"command", "push the box to the right"}};
  const std::map<std::string, std::string> left = {{"command", "push the box to the left"}};
  const Reply expected_right = dashboard_get(dashboard.options(), "/api/plan", right);
  const Reply expected_left = dashboard_get(dashboard.options(), "/api/plan", left);
  ASSERT_EQ(expected_right.status, 200);
  ASSERT_EQ(comparable(expected_right.body)["decision"], "left");
  ASSERT_FALSE(expected_left.body.empty());  // "pushing left" was not taught

  constexpr int kClients = 8, kRequests = 2000;
  auto load = [&](int requests, std::vector<int>& wrong, std::vector<int>& failed) {
    std::vector<std::thread> clients;
    for (int c = 0; c < kClients; ++c)
      clients.emplace_back([&, c] {
        httplib::Client client("127.0.0.1", dashboard.port());
        client.set_keep_alive(c % 2 == 0);  // half reuse their connection, half reconnect
        for (int i = c; i < requests; i += kClients) {
          const bool ask_right = i % 4 != 3;
          const auto r =
              client.Get(ask_right ? "/api/plan?command=push%20the%20box%20to%20the%20right"
                                   : "/api/plan?command=push%20the%20box%20to%20the%20left");
          if (!r) {
            ++failed[c];
            continue;
          }
          const Reply& expected = ask_right ? expected_right : expected_left;
          if (r->status != expected.status || comparable(r->body) != comparable(expected.body))
            ++wrong[c];
        }
      });
    for (auto& t : clients) t.join();
  };
  std::vector<int> wrong(kClients), failed(kClients);
  load(200, wrong, failed);  // warm up: the pool's threads, the allocator's arenas
  const long before = resident_kib();
  load(kRequests, wrong, failed);
  const long after = resident_kib();
  for (int c = 0; c < kClients; ++c) {
    EXPECT_EQ(wrong[c], 0) << "client " << c;
    EXPECT_EQ(failed[c], 0) << "client " << c;
  }
  // Flat: 2000 plans may not leave more than 16 MiB behind. Not under AddressSanitizer, whose
  // quarantine keeps freed memory (256 MiB by default; it grew 131 MiB here) to catch late uses.
#ifndef COGIL_ASAN
  EXPECT_LT(after - before, 16 * 1024) << before << " KiB -> " << after << " KiB";
#else
  (void)before, (void)after;
#endif
}

}  // namespace
}  // namespace cogil

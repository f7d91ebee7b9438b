// /api/plan on loopback under load: 8 clients, 2000 requests a round (Experiment 3A's location 3,
// the right arm rehearsed and rejected, the left approved). Reports throughput (requests/s) and
// the 50th and 99th percentile latency (ms) per request.
// Eigen (through the dashboard's headers) before httplib.h, whose macros break it.
#include "../test/running_dashboard.h"

#include <benchmark/benchmark.h>
#include <httplib.h>

#include <algorithm>
#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

namespace cogil {
namespace {

using Clock = std::chrono::steady_clock;

void BM_DashboardPlanLoad(benchmark::State& state) {
  const int clients = static_cast<int>(state.range(0));
  constexpr int kRequests = 2000;
  const test::RunningDashboard dashboard("load_bench");
  std::vector<double> latencies;
  std::mutex mutex;
  int errors = 0;
  double seconds = 0;
  for (auto _ : state) {
    const auto start = Clock::now();
    std::vector<std::thread> threads;
    for (int c = 0; c < clients; ++c)
      threads.emplace_back([&, c] {
        httplib::Client client("127.0.0.1", dashboard.port());
        client.set_keep_alive(true);
        std::vector<double> mine;
        int failed = 0;
        for (int i = c; i < kRequests; i += clients) {
          const auto t0 = Clock::now();
          const auto r = client.Get("/api/plan?command=push%20the%20box%20to%20the%20right");
          mine.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
          if (!r || r->status != 200) ++failed;
        }
        const std::lock_guard lock(mutex);
        latencies.insert(latencies.end(), mine.begin(), mine.end());
        errors += failed;
      });
    for (auto& t : threads) t.join();
    seconds += std::chrono::duration<double>(Clock::now() - start).count();
  }
  std::sort(latencies.begin(), latencies.end());
  auto percentile = [&](double p) {
    return latencies[std::min(latencies.size() - 1,
                              static_cast<std::size_t>(p * static_cast<double>(latencies.size())))];
  };
  state.counters["requests_per_s"] = static_cast<double>(latencies.size()) / seconds;
  state.counters["p50_ms"] = percentile(0.50);
  state.counters["p99_ms"] = percentile(0.99);
  state.counters["errors"] = errors;
}
BENCHMARK(BM_DashboardPlanLoad)
    ->Arg(8)
    ->Arg(1)
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kSecond);

}  // namespace
}  // namespace cogil

#include "core/parallel.h"

#include "core/beside.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <thread>

namespace cogil {
namespace {

TEST(Sweep, ResultsComeInTheCasesOrderWhateverTheThreads) {
  for (int threads : {1, 2, 7}) {
    SweepOptions options;
    options.threads = threads;
    const std::vector<long> squares = sweep(
        1000, [](std::size_t i) { return static_cast<long>(i * i); }, options);
    ASSERT_EQ(squares.size(), 1000u);
    for (std::size_t i = 0; i < squares.size(); ++i)
      ASSERT_EQ(squares[i], static_cast<long>(i * i));
  }
}

TEST(Sweep, EveryCaseRunsOnceAndOnSeveralThreads) {
  SweepOptions options;
  options.threads = 4;
  std::mutex mutex;
  std::vector<int> runs(200, 0);
  std::vector<std::thread::id> ids;
  (void)sweep(
      runs.size(),
      [&](std::size_t i) {
        std::this_thread::sleep_for(std::chrono::microseconds(200));
        const std::lock_guard lock(mutex);
        ++runs[i];
        ids.push_back(std::this_thread::get_id());
        return 0;
      },
      options);
  for (int r : runs) EXPECT_EQ(r, 1);
  std::sort(ids.begin(), ids.end());
  EXPECT_GT(std::unique(ids.begin(), ids.end()) - ids.begin(), 1);
}

TEST(Sweep, ASweepInsideASweepRunsOnItsCaseThread) {
  SweepOptions options;
  options.threads = 3;
  EXPECT_FALSE(in_sweep());
  const std::vector<int> nested = sweep(
      6,
      [&](std::size_t i) {
        const std::thread::id outer = std::this_thread::get_id();
        EXPECT_TRUE(in_sweep());
        const std::vector<int> inner = sweep(
            5,
            [&](std::size_t j) {
              EXPECT_EQ(std::this_thread::get_id(), outer);
              return static_cast<int>(i * 10 + j);
            },
            options);
        int sum = 0;
        for (int v : inner) sum += v;
        return sum;
      },
      options);
  EXPECT_FALSE(in_sweep());
  for (std::size_t i = 0; i < nested.size(); ++i)
    EXPECT_EQ(nested[i], static_cast<int>(50 * i + 10));
}

TEST(Sweep, TheFirstExceptionIsRethrownAfterAllStop) {
  SweepOptions options;
  options.threads = 3;
  EXPECT_THROW((void)sweep(
                   100,
                   [](std::size_t i) -> int {
                     if (i == 17) throw std::invalid_argument("case 17");
                     return 0;
                   },
                   options),
               std::invalid_argument);
}

TEST(Sweep, ProgressGoesToStderrOnlyWhenAskedAndAfterItsDelay) {
  SweepOptions options;
  options.threads = 2;
  options.label = "cases";
  options.progress = true;
  options.progress_after_s = 0;
  testing::internal::CaptureStderr();
  (void)sweep(
      5, [](std::size_t i) { return i; }, options);
  const std::string shown = testing::internal::GetCapturedStderr();
  EXPECT_NE(shown.find("cases: 5/5\n"), std::string::npos) << shown;
  options.progress_after_s = 3600;
  testing::internal::CaptureStderr();
  (void)sweep(
      5, [](std::size_t i) { return i; }, options);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  options.progress = false;
  options.progress_after_s = 0;
  testing::internal::CaptureStderr();
  (void)sweep(
      5, [](std::size_t i) { return i; }, options);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

TEST(Sweep, ThreadsComeFromTheEnvironmentWhenSet) {
  ::setenv("COGIL_THREADS", "3", 1);
  EXPECT_EQ(sweep_threads(), 3);
  ::setenv("COGIL_THREADS", "none", 1);
  EXPECT_GE(sweep_threads(), 1);
  ::unsetenv("COGIL_THREADS");
}

// Sets an environment variable for one scope.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) { ::setenv(name, value, 1); }
  ~ScopedEnv() { ::unsetenv(name_); }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
};

// beside(): the helper thread when it pays and is free; otherwise the caller's thread, when the
// result is asked for, and never when it is not. Results and exceptions come back through get().
TEST(Beside, RunsOnTheHelperWhenItPaysAndOnTheCallerOtherwise) {
  const std::thread::id caller = std::this_thread::get_id();
  const auto where = [] { return std::this_thread::get_id(); };
  {
    const ScopedEnv two("COGIL_THREADS", "2");
    ASSERT_TRUE(beside_pays());
    EXPECT_NE(beside(where).get(), caller);
    EXPECT_THROW(beside([]() -> int { throw std::runtime_error("the job's"); }).get(),
                 std::runtime_error);
    // While the helper works for one caller, more work runs on its caller.
    std::atomic<bool> release{false};
    Beside<std::thread::id> slow = beside([&] {
      while (!release.load()) std::this_thread::sleep_for(std::chrono::microseconds(100));
      return std::this_thread::get_id();
    });
    EXPECT_EQ(beside(where).get(), caller);
    release = true;
    EXPECT_NE(slow.get(), caller);
    // Work that waits longer than the watch: the waiting caller sleeps and is woken.
    EXPECT_EQ(beside([] {
                std::this_thread::sleep_for(4 * kBesideWatch);
                return 7;
              }).get(),
              7);
    // Work on the helper that hands on work runs it itself.
    EXPECT_TRUE(beside([&] { return beside(where).get() == std::this_thread::get_id(); }).get());
    const auto in_a_sweep =
        sweep(2, [&](std::size_t) { return beside(where).get() == std::this_thread::get_id(); });
    EXPECT_TRUE(in_a_sweep[0] && in_a_sweep[1]);
  }
  const ScopedEnv one("COGIL_THREADS", "1");
  EXPECT_FALSE(beside_pays());
  EXPECT_EQ(beside(where).get(), caller);
  bool ran = false;
  {
    Beside<void> unasked = beside([&] { ran = true; });
  }
  EXPECT_FALSE(ran);  // deferred work nobody asks for is never run
}

// The helper's round trip is measured where there is a helper, and says whether fine hand-offs
// pay. (No upper bound: a preempted bounce on a loaded machine takes milliseconds.)
TEST(Beside, TheHelpersRoundTripIsMeasuredWhereThereIsAHelper) {
  {
    const ScopedEnv two("COGIL_THREADS", "2");
    const double rt = helper_round_trip_ns();
    EXPECT_GT(rt, 0);
    // A measurement is cut short only when a thread is preempted: of 20, one at least completes.
    double least = kHelperFarApartNs;
    for (int i = 0; i < 20 && least >= kHelperFarApartNs; ++i)
      least = std::min(least, measure_helper_round_trip_ns());
    EXPECT_GT(least, 0);
    EXPECT_LT(least, kHelperFarApartNs);
    EXPECT_EQ(close_beside_pays(), rt < kCloseCoresRoundTripNs);
  }
  const ScopedEnv one("COGIL_THREADS", "1");
  EXPECT_LT(helper_round_trip_ns(), 0);
  EXPECT_FALSE(close_beside_pays());
}

// Offer: f runs on the helper exactly when begun_within() says the helper began it; withdrawn, it
// never runs. With no patience the caller and the helper race, and whoever wins, the two agree.
TEST(Offer, RunsOnTheHelperExactlyWhenItBeganThere) {
  const std::thread::id caller = std::this_thread::get_id();
  {
    const ScopedEnv two("COGIL_THREADS", "2");
    std::thread::id ran_on = caller;
    {
      Offer offer([&] { ran_on = std::this_thread::get_id(); });
      EXPECT_TRUE(offer.begun_within(std::chrono::seconds(5)));
      offer.wait();
    }
    EXPECT_NE(ran_on, caller);
    std::atomic<int> ran{0};
    int begun = 0, offered = 0;
    for (int i = 0; i < 50; ++i) {
      {
        Offer offer([&] { ++ran; });
        offered += offer.offered();
        begun += offer.begun_within(std::chrono::nanoseconds(0));
      }
      // The helper finds a withdrawn offer when it gets to it, and is free again after.
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    EXPECT_EQ(ran.load(), begun);
    EXPECT_GT(offered, 0);
    // While the helper works for another caller, an offer is not taken and never runs.
    std::atomic<bool> release{false}, started{false};
    Beside<void> busy = beside([&] {
      started = true;
      while (!release.load()) std::this_thread::sleep_for(std::chrono::microseconds(100));
    });
    for (int i = 0; i < 5000 && !started.load(); ++i)
      std::this_thread::sleep_for(std::chrono::microseconds(100));
    ASSERT_TRUE(started.load()) << "the helper did not take the busy job";
    bool ran_busy = false;
    {
      Offer offer([&] { ran_busy = true; });
      EXPECT_FALSE(offer.offered());
      EXPECT_FALSE(offer.begun_within(std::chrono::milliseconds(2)));
    }
    release = true;
    busy.get();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    EXPECT_FALSE(ran_busy);
  }
  const ScopedEnv one("COGIL_THREADS", "1");
  bool ran_alone = false;
  {
    Offer offer([&] { ran_alone = true; });
    EXPECT_FALSE(offer.begun_within(std::chrono::milliseconds(1)));
  }
  EXPECT_FALSE(ran_alone);
}

}  // namespace
}  // namespace cogil

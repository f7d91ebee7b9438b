// Acting from the page over real HTTP on loopback: the live status of a command arrives stage by
// stage in order, execute answers what `cogil execute --json` prints, teaching from uploaded
// demonstration files stores the behavior (a broken file is 400 and leaves the library
// byte-identical), and behaviors are added and removed as `cogil library` does.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include "core/files.h"
#include "core/test/cli_run.h"
#include "memory/library.h"
#include "robot/test/robot_test_util.h"
#include "server/dashboard.h"
#include "server/test/served.h"
#include "tools/demos/skeleton_streams.h"
// Last: its <resolv.h> defines `_res`, a name Eigen's headers use.
#include <httplib.h>
#include "core/test/paths.h"

namespace cogil {
namespace {

// Drops the fields that measure the computer (wall time) rather than the run.
void drop_wall_time(Json& j) {
  if (j.is_object()) {
    j.erase("wall_time");
    for (auto& [key, value] : j.items()) drop_wall_time(value);
  } else if (j.is_array()) {
    for (Json& value : j) drop_wall_time(value);
  }
}

TEST(DashboardActions, TheStagesOfACommandArriveInOrder) {
  const test::Served s;
  std::mutex mutex;
  std::string stream;
  std::atomic<bool> listening{false}, done{false};
  std::thread subscriber([&] {
    httplib::Client client("127.0.0.1", s.port);
    client.set_read_timeout(30, 0);
    client.Get("/api/events", [&](const char* data, std::size_t n) {
      const std::lock_guard lock(mutex);
      stream.append(data, n);
      listening = true;
      return !done && stream.find("\"executed\"") == std::string::npos;
    });
  });
  for (int i = 0; i < 200 && !listening; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(listening);
  httplib::Client client("127.0.0.1", s.port);
  client.set_read_timeout(60, 0);
  const auto r = client.Post("/api/execute", "command=push+the+box+to+the+right",
                             "application/x-www-form-urlencoded");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  subscriber.join();
  done = true;
  std::vector<Json> events;
  for (std::size_t at = 0; (at = stream.find("data: ", at)) != std::string::npos;) {
    const std::size_t end = stream.find('\n', at);
    events.push_back(Json::parse(stream.substr(at + 6, end - at - 6)));
    at = end;
  }
  std::vector<std::string> stages;
  for (const Json& e : events)
    if (stages.empty() || stages.back() != e["stage"]) stages.push_back(e["stage"]);
  // Location 3: the right arm's rehearsal fails, the left's passes (Experiment 3A).
  const std::vector<std::string> expected = {"parsing",   "sequencing", "generation",
                                             "rehearsal", "generation", "rehearsal",
                                             "decision",  "execution",  "executed"};
  EXPECT_EQ(stages, expected) << stream;
  std::vector<std::string> rehearsals;
  double last_t = -1;
  for (const Json& e : events) {
    EXPECT_EQ(e["task"], "command");
    if (e["stage"] == "rehearsal") rehearsals.push_back(e["detail"]);
    if (e["stage"] == "execution") {
      const double t = std::stod(e["detail"].get<std::string>());
      EXPECT_GT(t, last_t);  // execution progress moves forward
      last_t = t;
    }
  }
  EXPECT_EQ(rehearsals, (std::vector<std::string>{"right: collision_object", "left: ok"}));
  EXPECT_GT(last_t, 1.0);
}

TEST(DashboardActions, ExecuteAnswersWhatTheCommandLinePrints) {
  const test::Served s;
  httplib::Client client("127.0.0.1", s.port);
  client.set_read_timeout(60, 0);
  const auto r = client.Post("/api/execute", "command=push+the+box+to+the+right",
                             "application/x-www-form-urlencoded");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  Json served = Json::parse(r->body);
  const test::CliRun cli =
      test::run_cogil("execute --library " + s.files.options.library + " --scene " +
                      s.files.options.scene + " --command \"push the box to the right\" --json");
  ASSERT_EQ(cli.status, 0) << cli.err;
  Json printed = Json::parse(cli.out);
  EXPECT_EQ(served["execution"]["arm"], "left");
  EXPECT_GT(served["execution"]["displacement_along"].get<double>(), 5.0);
  drop_wall_time(served);
  drop_wall_time(printed);
  EXPECT_EQ(served, printed);
  const auto bad =
      client.Post("/api/execute", "command=sing+a+song", "application/x-www-form-urlencoded");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 400);
  EXPECT_NE(Json::parse(bad->body)["error"].get<std::string>().find("sing"), std::string::npos);
}

httplib::MultipartFormDataItems reaching_upload(int files) {
  httplib::MultipartFormDataItems items = {{"behavior", "reaching", "", ""}};
  for (int i = 1; i <= files; ++i) {
    char name[16];
    std::snprintf(name, sizeof name, "%02d.json", i);
    items.push_back({"demonstrations",
                     test::slurp(test::source_dir() + "/data/demos/reaching/" + name), name,
                     "application/json"});
  }
  return items;
}

TEST(DashboardActions, TeachingFromUploadedFilesStoresTheBehavior) {
  const test::Served s(test::Served::Library::pushing_only);
  httplib::Client client("127.0.0.1", s.port);
  client.set_read_timeout(30, 0);
  const std::string before = test::slurp(s.files.options.library);
  // A broken file among good ones: 400 naming it, and the library is not touched.
  auto broken = reaching_upload(4);
  broken.push_back({"demonstrations", R"({"behavior": "reaching", "samples": [{"t": 0,)",
                    "broken.json", "application/json"});
  const auto refused = client.Post("/api/teach", broken);
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->status, 400) << refused->body;
  const std::string error = Json::parse(refused->body)["error"];
  EXPECT_EQ(error.rfind("broken.json", 0), 0u) << error;
  EXPECT_EQ(error.find("cogil_upload"), std::string::npos) << error;  // names the upload only
  EXPECT_EQ(test::slurp(s.files.options.library), before);
  // The 16 demonstrations of Experiment 1A: stored, with the features `cogil teach` finds.
  const auto taught = client.Post("/api/teach", reaching_upload(16));
  ASSERT_TRUE(taught);
  ASSERT_EQ(taught->status, 200) << taught->body;
  const Json lesson = Json::parse(taught->body);
  EXPECT_EQ(lesson["demonstrations"], 16);
  const test::TempDir dir("dashboard_teach_cli");
  std::string files;
  for (int i = 1; i <= 16; ++i) {
    char name[16];
    std::snprintf(name, sizeof name, "/%02d.json", i);
    files += " " + test::source_dir() + "/data/demos/reaching" + name;
  }
  const test::CliRun cli = test::run_cogil("teach --library " + (dir / "lib.db") +
                                           " --behavior reaching" + files + " --json");
  ASSERT_EQ(cli.status, 0) << cli.err;
  const Json printed = Json::parse(cli.out);
  EXPECT_EQ(lesson["features"], printed["features"]);
  EXPECT_EQ(lesson["scores"], printed["scores"]);
  bool stored = false;
  for (const Behavior& b : BehaviorLibrary(s.files.options.library).behaviors())
    stored = stored || (b.name == "reaching" && to_int(b.pre) == 0 && to_int(b.post) == 1);
  EXPECT_TRUE(stored);
}

// Recording with the dialogue's cues from the page: a skeleton stream of three reaches and the
// teacher's timed cues, uploaded, run Appendix E's dialogue as `cogil dialogue --skeleton --cues`
// does (the same answers and the same lesson), and reaching is stored; a cue line without a time
// is 400 naming the line, and the library stays byte-identical.
TEST(DashboardActions, RecordingWithTheDialoguesCuesLearnsAsTheCommandLineDoes) {
  const test::Served s(test::Served::Library::pushing_only);
  const Box box = read_scene(s.files.options.scene).objects.front();
  const RecordedSession session = reaching_session(
      3, box,
      {test::isac().arm(Arm::right).shoulder, test::isac().workspace(Arm::right).length_arm});
  const test::TempDir dir("dashboard_record");
  write_kinect_csv(session.poses, {}, {}, dir / "s.csv");
  const std::string cues = session_cues(session, "reaching", true);
  std::ofstream(dir / "cues.txt") << cues;
  const std::string stream = test::slurp(dir / "s.csv");
  httplib::Client client("127.0.0.1", s.port);
  client.set_read_timeout(60, 0);
  const std::string before = test::slurp(s.files.options.library);
  const auto refused = client.Post(
      "/api/dialogue", httplib::MultipartFormDataItems{{"cues", cues + "I am ready\n", "", ""},
                                                       {"skeleton", stream, "s.csv", "text/csv"}});
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->status, 400) << refused->body;
  const std::string error = Json::parse(refused->body)["error"];
  EXPECT_EQ(error.rfind("cues.txt: line ", 0), 0u) << error;
  EXPECT_EQ(test::slurp(s.files.options.library), before);

  const auto recorded = client.Post(
      "/api/dialogue", httplib::MultipartFormDataItems{{"cues", cues, "", ""},
                                                       {"arm", "right", "", ""},
                                                       {"skeleton", stream, "s.csv", "text/csv"}});
  ASSERT_TRUE(recorded);
  ASSERT_EQ(recorded->status, 200) << recorded->body;
  const Json page = Json::parse(recorded->body);
  const test::CliRun cli = test::run_cogil(
      "dialogue --library " + (dir / "lib.db") + " --skeleton " + (dir / "s.csv") + " --scene " +
      s.files.options.scene + " --cues " + (dir / "cues.txt") + " --json");
  ASSERT_EQ(cli.status, 0) << cli.err;
  const Json printed = Json::parse(cli.out);
  ASSERT_EQ(page["turns"].size(), printed["turns"].size());
  int acquired = 0;
  for (std::size_t i = 0; i < page["turns"].size(); ++i) {
    EXPECT_EQ(page["turns"][i]["robot"], printed["turns"][i]["robot"]) << i;
    acquired += page["turns"][i].contains("acquired");
  }
  EXPECT_EQ(acquired, 3);
  ASSERT_EQ(page["learned"].size(), 1u) << page.dump(1);
  EXPECT_EQ(page["learned"][0]["features"], printed["learned"][0]["features"]);
  EXPECT_EQ(page["learned"][0]["scores"], printed["learned"][0]["scores"]);
  EXPECT_EQ(page["learned"][0]["demonstrations"], 3);
  bool stored = false;
  for (const Behavior& b : BehaviorLibrary(s.files.options.library).behaviors())
    stored = stored || (b.name == "reaching" && to_int(b.post) == 1);
  EXPECT_TRUE(stored);
}

TEST(DashboardActions, BehaviorsAreAddedAndRemovedAsTheCommandLineDoes) {
  const test::Served s;
  httplib::Client client("127.0.0.1", s.port);
  const std::string form = "application/x-www-form-urlencoded";
  const std::string before = test::slurp(s.files.options.library);
  const auto bad = client.Post("/api/library/add", "name=waving&pre=9&internal=0&post=1", form);
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 400);
  EXPECT_NE(Json::parse(bad->body)["error"].get<std::string>().find("pre"), std::string::npos);
  EXPECT_EQ(test::slurp(s.files.options.library), before);
  const auto added = client.Post("/api/library/add", "name=waving&pre=0&internal=0&post=2", form);
  ASSERT_TRUE(added);
  ASSERT_EQ(added->status, 200) << added->body;
  EXPECT_EQ(Json::parse(added->body)["added"]["post"], 2);
  const test::CliRun listed =
      test::run_cogil("library --library " + s.files.options.library + " --json");
  EXPECT_NE(listed.out.find("\"waving\""), std::string::npos);
  const auto removed = client.Post("/api/library/remove", "name=waving", form);
  ASSERT_TRUE(removed);
  EXPECT_EQ(removed->status, 200);
  EXPECT_EQ(Json::parse(removed->body)["removed"], "waving");
  const auto again = client.Post("/api/library/remove", "name=waving", form);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->status, 400);
  EXPECT_EQ(client.Post("/api/nothing", "", form)->status, 404);
}

}  // namespace
}  // namespace cogil

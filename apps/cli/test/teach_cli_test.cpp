// `cogil teach` and `cogil dialogue` on the real binary and a real SQLite file.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/files.h"
#include "core/test/cli_run.h"
#include "primitives/dmp.h"

namespace cogil::test {
namespace {

using nlohmann::json;

// Every file of a bundled set, space-separated.
std::string set_files(const std::string& set) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(demos(set)))
    names.push_back(e.path().string());
  std::sort(names.begin(), names.end());
  std::string s;
  for (const auto& n : names) s += " " + n;
  return s;
}

json teach(const std::string& db, const std::string& behavior, const std::string& files) {
  const CliRun r =
      run_cogil("teach --library " + db + " --behavior \"" + behavior + "\"" + files + " --json");
  EXPECT_EQ(r.status, 0) << behavior << ": " << r.err;
  return r.status == 0 ? json::parse(r.out) : json();
}

json features(int pre, int internal, int post) {
  return {{"pre", pre}, {"internal", internal}, {"post", post}};
}

TEST(TeachCli, BundledSetsGiveTable27Features) {
  TempDir dir("teach_t27");
  const std::string db = dir / "lib.db";
  struct Case {
    const char *set, *behavior;
    json expected;
  };
  const Case cases[] = {{"reaching", "reaching", features(0, 0, 1)},
                        {"reaching_coaching", "reaching", features(0, 0, 1)},
                        {"pushing_left", "pushing left", features(1, 0, 1)},
                        {"pushing_right", "pushing right", features(1, 0, 1)},
                        {"pushing_left_coaching", "pushing left", features(1, 0, 1)},
                        {"pushing_right_coaching", "pushing right", features(1, 0, 1)},
                        {"grasping", "grasping", features(1, 0, 3)},
                        {"releasing", "releasing", features(3, 0, 4)},
                        {"yoyo_cyclic", "yo-yo motion", features(3, 1, 3)}};
  for (const Case& c : cases) {
    const json j = teach(db, c.behavior, set_files(c.set));
    EXPECT_EQ(j["features"], c.expected) << c.set;
    EXPECT_EQ(j["behavior"], c.behavior);
    EXPECT_EQ(j["stored"], true);
    EXPECT_EQ(j["scores"]["pre"].size(), 4u);
    EXPECT_EQ(j["scores"]["internal"].size(), 3u);
    EXPECT_EQ(j["scores"]["post"].size(), 4u);
  }
  const json reach = teach(db, "reaching", set_files("reaching"));
  EXPECT_EQ(reach["demonstrations"], 16);
  // Reported, not bounded here: speed is `cogil bench`'s (teach_16_reaching_ms), never a timed
  // test's (this one failed under AddressSanitizer at 80 ms).
  EXPECT_GT(reach["teach_us"].get<double>(), 0);
  const json coached = teach(db, "pushing left", set_files("pushing_left_coaching"));
  EXPECT_EQ(coached["source"], "coaching");
  ASSERT_TRUE(coached.contains("coaching"));
  EXPECT_EQ(coached["coaching"]["successes"], 4);
  const json cyclic = teach(db, "yo-yo motion", set_files("yoyo_cyclic"));
  EXPECT_EQ(cyclic["kind"], "cycles");
  EXPECT_EQ(cyclic["examples"], 5);
  const json lib = json::parse(run_cogil("library --library " + db + " --json").out);
  for (const json& b : lib["behaviors"])
    if (b["name"] == "yo-yo motion") {
      EXPECT_TRUE(b["models"].contains("latent"));
      EXPECT_TRUE(b["models"].contains("projection"));
      EXPECT_TRUE(b["models"]["original"].contains("dmp"));
    }
}

// Experiment 2 without any edge or behavior entered by hand: the new behavior joins the graph by
// matching its pre-condition with grasping's post-result.
TEST(TeachCli, SegmentedSequenceAddsANewBehaviorToTheGraph) {
  TempDir dir("teach_yoyo");
  const std::string db = dir / "lib.db";
  teach(db, "reaching", set_files("reaching"));
  teach(db, "grasping", set_files("grasping"));
  const json j = teach(db, "yo-yo motion", set_files("yoyo_playing"));
  EXPECT_EQ(j["kind"], "segments");
  EXPECT_EQ(j["features"], features(3, 1, 3));
  ASSERT_EQ(j["segments"].size(), 3u);
  EXPECT_EQ(j["segments"][0]["matches"], json::array({"reaching"}));
  EXPECT_EQ(j["segments"][1]["matches"], json::array({"grasping"}));
  EXPECT_TRUE(j["segments"][2]["matches"].empty());
  const json graph = json::parse(run_cogil("graph --library " + db + " --json").out);
  EXPECT_NE(std::find(graph["edges"].begin(), graph["edges"].end(),
                      json::array({"grasping", "yo-yo motion"})),
            graph["edges"].end())
      << graph.dump();
  const CliRun s = run_cogil("sequence --library " + db + " --command \"play the yo-yo\" --json");
  ASSERT_EQ(s.status, 0) << s.err;
  EXPECT_EQ(json::parse(s.out)["sequence"],
            json::array({"starting", "reaching", "grasping", "yo-yo motion", "ending"}));
}

TEST(TeachCli, TaughtBehaviorsPlanLikeHandEnteredOnes) {
  TempDir dir("teach_plan");
  const std::string taught = dir / "taught.db", manual = dir / "manual.db";
  teach(taught, "reaching", set_files("reaching"));
  teach(taught, "pushing right", set_files("pushing_right"));
  teach(taught, "pushing left", set_files("pushing_left"));
  run_cogil("library --library " + manual + " --add reaching --pre 0 --internal 0 --post 1");
  run_cogil("library --library " + manual +
            " --add \"pushing right\" --pre 1 --internal 0 --post 1");
  run_cogil("library --library " + manual +
            " --add \"pushing left\" --pre 1 --internal 0 --post 1");
  int arms_used = 0;
  for (const char* y : {"50", "-40", "0"})
    for (const char* dir_word : {"right", "left"}) {
      const std::string scene = dir / (std::string("s") + y + ".json");
      write_file(scene,
                 std::string(R"({"table_z": -46, "objects": [{"name": "box", "position": [40, )") +
                     y + R"(, -46], "size": [18, 18, 12]}]})");
      const std::string args =
          " --scene " + scene + " --command \"push the box to the " + dir_word + "\" --json";
      const CliRun a = run_cogil("plan --library " + taught + args);
      const CliRun b = run_cogil("plan --library " + manual + args);
      ASSERT_EQ(a.status, 0) << a.err;
      ASSERT_EQ(b.status, 0) << b.err;
      const json ja = json::parse(a.out), jb = json::parse(b.out);
      EXPECT_EQ(ja["sequence"], jb["sequence"]);
      EXPECT_EQ(ja["decision"], jb["decision"]) << y << " " << dir_word;
      EXPECT_EQ(ja["attempts"], jb["attempts"]);
      EXPECT_EQ(ja["trajectory"], jb["trajectory"]);
      arms_used += ja["decision"] == "right" || ja["decision"] == "left";
    }
  EXPECT_GE(arms_used, 4);
}

TEST(TeachCli, LearnedDmpReproducesItsDemonstration) {
  TempDir dir("teach_dmp");
  const std::string db = dir / "lib.db";
  for (const char* file :
       {"reaching_coaching/01.json", "reaching/01.json", "pushing_left/03.json"}) {
    const std::string path = demos("") + file;
    const Demonstration demo = read_demonstration(path);
    teach(db, demo.behavior, " " + path);
    const json lib = json::parse(run_cogil("library --library " + db + " --json").out);
    for (const json& b : lib["behaviors"]) {
      if (b["name"] != demo.behavior) continue;
      const Dmp dmp = parse_dmp(JsonField(b["models"]["original"]["dmp"], "library", "dmp"));
      // The demonstrated start, goal and duration (the recording's ends, its jitter averaged).
      RolloutSpec spec = demonstrated_spec(dmp);
      spec.dt = 0.01;
      EXPECT_NEAR(spec.tau, demo.samples.back().t - demo.samples.front().t, 1e-9);
      EXPECT_LT((spec.start - demo.samples.front().hand).norm(), 1.5);
      const Trajectory r = rollout(dmp, spec);
      const double t0 = demo.samples.front().t;
      double sum = 0, worst = 0;
      for (const Sample& s : demo.samples) {
        const double e = (position_at(r, s.t - t0) - s.hand).norm();
        sum += e * e;
        worst = std::max(worst, e);
      }
      const double rms = std::sqrt(sum / double(demo.samples.size()));
      EXPECT_LT(rms, 1.0) << file;
      if (demo.source == "coaching") {
        EXPECT_LT(worst, 1.0) << file;  // encoder-quality samples
      }
    }
  }
}

TEST(TeachCli, BadInputExitsTwoAndLeavesTheLibraryAsItWas) {
  TempDir dir("teach_bad");
  const std::string db = dir / "lib.db";
  teach(db, "reaching", set_files("reaching_coaching"));
  const std::string before = slurp(db);
  const std::string good = slurp(demos("reaching/02.json"));
  auto variant = [&](const std::string& name, const std::string& text) {
    write_file(dir / name, text);
    return dir / name;
  };
  auto replaced = [&](std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    return at == std::string::npos ? text : text.replace(at, from.size(), to);
  };
  const std::string csv_meta =
      R"({"behavior": "reaching", "target": {"start": [42, -12, -46], "size": [18, 18, 12]}})";
  variant("nan.json", csv_meta);
  struct Case {
    std::string file, behavior, must_name;
    bool with_good = true;  // after a good demonstration
  };
  const Case cases[] = {
      {variant("truncated.json", good.substr(0, good.size() / 2)), "reaching", "not valid JSON"},
      {variant("one.json", R"({"behavior": "reaching", "samples": [{"t": 0, "hand": [1, 2, 3]}],
           "target": {"start": [42, -12, -46], "size": [18, 18, 12]}})"),
       "reaching", "samples"},
      {variant("nan.csv", "t,x,y,z,grip\n0,1,2,3,0\n0.1,nan,2,3,0\n"), "reaching", "nan"},
      {variant("backwards.json", replaced(good, "\"t\":0.067", "\"t\":0.01")), "reaching",
       "samples[2].t"},
      {demos("pushing_left/01.json"), "reaching", "behavior"},
      {demos("reaching/03.json"), "pushing left", "stored behavior", false},
      {demos("yoyo_playing/01.json"), "yo-yo motion", "behavior", false},  // grasping unknown
  };
  for (const Case& c : cases) {
    const CliRun r =
        run_cogil("teach --library " + db + " --behavior \"" + c.behavior + "\" " +
                  (c.with_good ? demos("reaching/01.json") + " " : "") + c.file + " --json");
    EXPECT_EQ(r.status, 2) << c.file << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_NE(r.err.find(c.file), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.must_name), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(slurp(db), before) << c.file;
  }
  // A library the failed command would have created is not left behind.
  const std::string fresh = dir / "fresh.db";
  EXPECT_EQ(run_cogil("teach --library " + fresh + " --behavior reaching " +
                      demos("pushing_left/01.json"))
                .status,
            2);
  EXPECT_FALSE(std::filesystem::exists(fresh));
}

TEST(DialogueCli, LearnsABehaviorFromBundledFiles) {
  TempDir dir("dialogue");
  const std::string db = dir / "lib.db";
  std::string script = "I will show you how to use the reaching the object behavior\n";
  const char* ordinals[] = {"first", "second", "third", "fourth"};
  for (int i = 0; i < 4; ++i)
    script += std::string("That's the ") + ordinals[i] + " demonstration\nI am ready\n" +
              demos("reaching_coaching/0" + std::to_string(i + 1) + ".json") + "\nStop recording\n";
  script +=
      "That\xE2\x80\x99s the end of the demonstrations\npush the box to the right\nfly away\n";
  write_file(dir / "script.txt", script);
  const CliRun r = run_with_input("dialogue --library " + db + " --json", dir / "script.txt");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["learned"].size(), 1u);
  EXPECT_EQ(j["learned"][0]["behavior"], "reaching");
  EXPECT_EQ(j["learned"][0]["features"], features(0, 0, 1));
  EXPECT_EQ(j["learned"][0]["demonstrations"], 4);
  const json& turns = j["turns"];
  ASSERT_EQ(turns.size(), 1 + 4 * 4 + 3u);
  EXPECT_NE(turns[18]["robot"].get<std::string>().find("pushing right"), std::string::npos)
      << turns[18];
  EXPECT_NE(turns[19]["robot"].get<std::string>().find("did not understand"), std::string::npos);
  const json lib = json::parse(run_cogil("library --library " + db + " --json").out);
  bool found = false;
  for (const json& b : lib["behaviors"]) found = found || b["name"] == "reaching";
  EXPECT_TRUE(found);
  // Without --json: one reply a line.
  const CliRun text = run_with_input("dialogue --library " + db, dir / "script.txt");
  EXPECT_EQ(std::count(text.out.begin(), text.out.end(), '\n'), 20);
}

}  // namespace
}  // namespace cogil::test

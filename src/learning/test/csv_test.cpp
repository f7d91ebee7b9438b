#include "learning/csv.h"

#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"

namespace cogil {
namespace {

const Json kMeta = Json::parse(R"({"behavior": "reaching", "teacher": "t1", "arm": "left",
  "target": {"name": "box", "start": [40, -40, -46], "size": [18, 18, 12]}})");

std::string error_of(const std::string& csv, const Json& meta = kMeta) {
  try {
    parse_demonstration_csv(csv, "demo.csv", meta, "demo.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Csv, ReadsSamplesAndTheTargetBeside) {
  const std::string dir = ::testing::TempDir();
  std::ofstream(dir + "/reach.csv") << "t,x,y,z,grip\n# a comment\n0,30,-25,-20,0\n\n"
                                       "0.5, 35.5, -30, -30, 0\r\n1.0,40,-40,-33,1\n";
  std::ofstream(dir + "/reach.json") << kMeta.dump();
  const Demonstration d = read_demonstration_csv(dir + "/reach.csv");
  ASSERT_EQ(d.samples.size(), 3u);
  EXPECT_EQ(d.samples[1].t, 0.5);
  EXPECT_TRUE(d.samples[1].hand.isApprox(Vec3(35.5, -30, -30)));
  EXPECT_EQ(d.samples[2].grip, 1);
  EXPECT_EQ(d.arm, Arm::left);
  EXPECT_EQ(d.target.end, d.target.start);
}

TEST(Csv, ErrorsNameFileLineAndColumn) {
  EXPECT_EQ(error_of("t,x,y,z,grip\n0,1,2,3,0\n0.1,1,abc,3,0\n"),
            "demo.csv:3: column 3 (y): 'abc' is not a finite number");
  EXPECT_EQ(error_of("0,1,2,3,0\n0.1,1,2,3\n"), "demo.csv:2: 4 columns expected 5 (t,x,y,z,grip)");
  EXPECT_EQ(error_of("0,1,2,3,0\n0.1,1,2,3,2\n"),
            "demo.csv:2: column 5 (grip): '2' is not 0 (open) or 1 (closed)");
  EXPECT_EQ(error_of("0,1,2,3,0\n0,1,2,3,0\n"),
            "demo.csv:2: column 1 (t): '0' is not after the previous sample's time (time must "
            "increase)");
  EXPECT_EQ(error_of("t,x,why,z,grip\n"),
            "demo.csv:1: column 3: 'why' is not the header 't,x,y,z,grip'");
  EXPECT_EQ(error_of("0,1,2,inf,0\n"), "demo.csv:1: column 4 (z): 'inf' is not a finite number");
  EXPECT_EQ(error_of("0,1,2,3,0\n"), "demo.csv: 1 samples are fewer than two");
}

TEST(Csv, MetaErrorsNameTheJsonFile) {
  Json no_target = kMeta;
  no_target.erase("target");
  EXPECT_EQ(error_of("0,1,2,3,0\n1,1,2,3,0\n", no_target), "demo.json: target: is missing");
  Json with_samples = kMeta;
  with_samples["samples"] = Json::array();
  EXPECT_EQ(error_of("0,1,2,3,0\n1,1,2,3,0\n", with_samples),
            "demo.json: samples: must not be given: the samples come from demo.csv");
}

TEST(Csv, MissingFilesAreInputErrors) {
  EXPECT_THROW(read_demonstration_csv("/nonexistent/demo.csv"), InputError);
  const std::string dir = ::testing::TempDir();
  std::ofstream(dir + "/lonely.csv") << "0,1,2,3,0\n1,1,2,3,0\n";
  EXPECT_THROW(read_demonstration_csv(dir + "/lonely.csv", dir + "/missing.json"), InputError);
}

}  // namespace
}  // namespace cogil

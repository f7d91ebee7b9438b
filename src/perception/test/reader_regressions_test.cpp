// Inputs the fuzzers (fuzz/) and their review turned up, each once mishandled by a reader of
// perception (a crash, undefined behaviour or a wrong value accepted): now an InputError naming
// the file and the line or field, as every bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "perception/camera.h"
#include "perception/skeleton.h"

namespace cogil {
namespace {

std::string temp_file(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("cogil_perception_regression_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

template <typename F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A hierarchy of right-arm joints and one frame of zeros, with `extra` spliced in before MOTION.
std::string bvh(const std::string& frames_line, const std::string& nested = "") {
  return "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Zposition\n"
         " JOINT RightArm\n {\n  OFFSET -19 0 0\n  CHANNELS 0\n"
         "  JOINT RightForeArm\n  {\n   OFFSET 0 -30 0\n   CHANNELS 0\n"
         "   JOINT RightHand\n   {\n    OFFSET 0 -27 0\n    CHANNELS 0\n" +
         nested + "    End Site\n    {\n     OFFSET 0 -8 0\n    }\n   }\n  }\n }\n}\nMOTION\n" +
         frames_line + "\nFrame Time: 0.033\n0 0 0\n";
}

TEST(ReaderRegressions, TheBvhReaderReadsTheHierarchyItRefusesBelow) {
  const std::string file = temp_file("ok.bvh", bvh("Frames: 1"));
  const SkeletonStream s = read_bvh(file, {});
  ASSERT_EQ(s.frames.size(), 1u);
  EXPECT_TRUE(s.frames[0].complete());
  std::filesystem::remove(file);
}

// Joints nested 100 000 deep recursed once per level and overflowed the stack (a crash).
TEST(ReaderRegressions, ABvhNestedDeeperThanAnyBodyIsRefused) {
  std::string nested;
  for (int i = 0; i < 100000; ++i)
    nested += "JOINT j" + std::to_string(i) + " { OFFSET 0 0 0 CHANNELS 0\n";
  for (int i = 0; i < 100000; ++i) nested += "}\n";
  const std::string file = temp_file("deep.bvh", bvh("Frames: 1", nested));
  const std::string e = input_error([&] { read_bvh(file, {}); });
  EXPECT_NE(e.find("deeper than 64 levels"), std::string::npos) << e;
  EXPECT_NE(e.find(file + ": line "), std::string::npos) << e;
  std::filesystem::remove(file);
}

// "Frames: 1e300" was converted to int (undefined behaviour); a count beyond the file's lines
// cannot be there.
TEST(ReaderRegressions, ABvhFrameCountBeyondTheFileIsRefused) {
  for (const char* frames : {"Frames: 1e300", "Frames: 4294967296", "Frames: 1000"}) {
    const std::string file = temp_file("frames.bvh", bvh(frames));
    const std::string e = input_error([&] { read_bvh(file, {}); });
    EXPECT_NE(e.find("is not a frame count"), std::string::npos) << frames << ": " << e;
    std::filesystem::remove(file);
  }
}

// A width of 2^32 + 640 was narrowed to 640 and accepted.
TEST(ReaderRegressions, ACameraSizeBeyondIntIsRefused) {
  const Json camera = Json::parse(R"({"width": 4294967936, "height": 480, "fx": 525, "fy": 525,
      "cx": 319.5, "cy": 239.5, "position": [-10, 0, 45], "look_at": [55, 0, -46]})");
  const std::string e = input_error([&] { parse_camera(JsonField(camera, "camera.json")); });
  EXPECT_NE(e.find("camera.json: width"), std::string::npos) << e;
}

}  // namespace
}  // namespace cogil

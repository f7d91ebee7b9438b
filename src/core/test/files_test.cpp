// The scene and demonstration files of CONTRACT.md: read back what was written, and every kind of
// bad input an InputError naming the file, the field and the value.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/files.h"
#include "core/read_file.h"

namespace cogil {
namespace {

std::string temp_file(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("cogil_core_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

// The InputError's message, "" when `f` did not throw one.
template <typename F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Every byte comes back (NUL, CR, no final newline); a missing file and a folder give nothing, and
// read_file_contents names the file.
TEST(ReadFile, GivesEveryByteOrNothing) {
  std::string bytes = "a";
  bytes += '\0';
  bytes +=
      "b\r\n\xff\x01"
      "end";
  const std::string path = temp_file("bytes.bin", bytes);
  EXPECT_EQ(file_contents(path), bytes);
  EXPECT_EQ(read_file_contents(path), bytes);
  EXPECT_EQ(file_contents(temp_file("empty.txt", "")), "");
  const std::string missing = path + ".missing";
  EXPECT_FALSE(file_contents(missing));
  EXPECT_FALSE(file_contents(std::filesystem::temp_directory_path()));
  const std::string why = input_error([&] { read_file_contents(missing); });
  EXPECT_NE(why.find(missing), std::string::npos) << why;
  EXPECT_NE(why.find("cannot be opened"), std::string::npos) << why;
  std::filesystem::remove(path);
}

Json box_scene() {
  return Json::parse(R"({"table_z": -46,
    "objects": [{"name": "box", "position": [40, -40, -46], "size": [18, 18, 12], "color": "yellow"}],
    "obstacles": [{"name": "wall", "position": [40, -10, -46], "size": [5, 5, 20]}]})");
}

Json reach_demo() {
  return Json::parse(R"({"behavior": "reaching", "teacher": "t1", "arm": "right",
    "source": "observation",
    "samples": [{"t": 0, "hand": [30, -25, -20], "grip": 0}, {"t": 0.5, "hand": [40, -40, -30]}],
    "target": {"name": "box", "start": [40, -40, -46], "size": [18, 18, 12]}})");
}

TEST(Scene, WrittenAndReadBackIsTheSame) {
  const Scene scene = parse_scene(box_scene(), "scene.json");
  const Scene again = parse_scene(to_json(scene), "again");
  ASSERT_EQ(again.objects.size(), 1u);
  ASSERT_EQ(again.obstacles.size(), 1u);
  EXPECT_EQ(again.objects[0].name, "box");
  EXPECT_EQ(again.objects[0].position, Vec3(40, -40, -46));
  EXPECT_EQ(again.obstacles[0].size, Vec3(5, 5, 20));
  EXPECT_EQ(again.table_z, -46);
  EXPECT_EQ(to_json(again), to_json(scene));
}

TEST(Scene, BadScenesNameTheFieldAndTheValue) {
  struct Case {
    const char* pointer;
    Json value;
    const char* expected;  // in the message
  };
  const Case cases[] = {
      {"/objects/0/size/2", -3, "objects[0].size[2]"},
      {"/objects/0/position/2", -20, "not on the table"},
      {"/obstacles/0/position", Json::array({40, -40, -46}), "overlap"},
      {"/objects/0/position/0", "forty", "objects[0].position[0]"},
      {"/table_z", nullptr, "table_z"},
  };
  for (const Case& c : cases) {
    Json j = box_scene();
    j[Json::json_pointer(c.pointer)] = c.value;
    const std::string message = input_error([&] { parse_scene(j, "scene.json"); });
    EXPECT_NE(message.find("scene.json"), std::string::npos) << c.pointer << ": " << message;
    EXPECT_NE(message.find(c.expected), std::string::npos) << c.pointer << ": " << message;
  }
  Json twice = box_scene();
  twice["objects"].push_back(twice["objects"][0]);
  twice["objects"][1]["position"] = Json::array({70, 20, -46});
  EXPECT_NE(input_error([&] { parse_scene(twice, "s"); }).find("names an object twice"),
            std::string::npos);
  Json stacked = box_scene();  // a box on top of another box stands
  stacked["objects"].push_back(
      {{"name", "top"}, {"position", {40, -40, -34}}, {"size", {6, 6, 6}}});
  EXPECT_EQ(parse_scene(stacked, "s").objects.size(), 2u);
}

TEST(JsonFile, UnreadableFilesAreInputErrorsNamingTheFile) {
  const std::string empty = temp_file("empty.json", "  \n");
  const std::string broken = temp_file("broken.json", "{\"table_z\": -46,");
  const std::string huge = temp_file("huge.json", "{\"table_z\": 1e999}");
  EXPECT_NE(input_error([&] { read_scene(empty); }).find("is empty"), std::string::npos);
  EXPECT_NE(input_error([&] { read_scene(broken); }).find("is not valid JSON"), std::string::npos);
  const std::string out_of_range = input_error([&] { read_scene(huge); });
  EXPECT_NE(out_of_range.find(huge), std::string::npos) << out_of_range;
  EXPECT_NE(out_of_range.find("out of range"), std::string::npos) << out_of_range;
  EXPECT_NE(input_error([&] { read_scene("/no/such/scene.json"); }).find("cannot be opened"),
            std::string::npos);
  for (const auto& p : {empty, broken, huge}) std::filesystem::remove(p);
}

TEST(Demonstration, ReadsTheContractsFields) {
  const Demonstration d = parse_demonstration(reach_demo(), "demo.json");
  EXPECT_EQ(d.behavior, "reaching");
  EXPECT_EQ(d.arm, Arm::right);
  ASSERT_EQ(d.samples.size(), 2u);
  EXPECT_EQ(d.samples[1].hand, Vec3(40, -40, -30));
  EXPECT_EQ(d.samples[1].grip, 0);
  EXPECT_EQ(d.target.end, d.target.start);  // absent "end": the object did not move
}

TEST(Demonstration, BadDemonstrationsNameTheFieldAndTheValue) {
  struct Case {
    const char* pointer;
    Json value;
    const char* expected;
  };
  const Case cases[] = {
      {"/samples/1/t", 0, "samples[1].t"},
      {"/samples/0/grip", 2, "is not 0 (open) or 1 (closed)"},
      {"/arm", "middle", "is not 'right' or 'left'"},
      {"/source", "dream", "source"},
      {"/target/size/0", 0, "target.size[0]"},
      {"/samples", Json::array({{{"t", 0}, {"hand", {1, 2, 3}}}}), "fewer than two samples"},
  };
  for (const Case& c : cases) {
    Json j = reach_demo();
    j[Json::json_pointer(c.pointer)] = c.value;
    const std::string message = input_error([&] { parse_demonstration(j, "demo.json"); });
    EXPECT_NE(message.find("demo.json"), std::string::npos) << c.pointer << ": " << message;
    EXPECT_NE(message.find(c.expected), std::string::npos) << c.pointer << ": " << message;
  }
}

}  // namespace
}  // namespace cogil

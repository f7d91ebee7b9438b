// fuzz: writes the seed corpora of fuzz/corpus from the project's own writers and bundled data
// (fuzz_make_seeds DIR). Small on purpose: a few short, valid inputs per reader.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "core/files.h"
#include "learning/demo_sets.h"
#include "perception/camera.h"
#include "primitives/dmp.h"
#include "primitives/reproduction.h"
#include "primitives/rhythmic_dmp.h"
#include "speech/wav.h"
#include "tools/demos/skeleton_streams.h"
#include "wire/packets.h"

namespace fs = std::filesystem;
using namespace cogil;

namespace {

fs::path g_root;

fs::path corpus(const std::string& name) {
  const fs::path dir = g_root / name;
  fs::create_directories(dir);
  return dir;
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

void write_bytes(const fs::path& path, const wire::Bytes& bytes) {
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
}

Demonstration short_demo(const std::string& file, std::size_t samples) {
  Demonstration d = read_demonstration(data_path("demos/" + file));
  const std::size_t step = std::max<std::size_t>(1, d.samples.size() / samples);
  std::vector<Sample> kept;
  for (std::size_t i = 0; i < d.samples.size(); i += step) kept.push_back(d.samples[i]);
  d.samples = kept;
  return d;
}

void scenes() {
  Scene one;
  one.objects.push_back({"box", Vec3(40, -40, -46), Vec3(18, 18, 12), "yellow"});
  write_text(corpus("scene") / "one_box.json", to_json(one).dump());
  Scene two = one;
  two.objects.push_back({"ball", Vec3(40, 25, -46), Vec3(8, 8, 8), "red"});
  two.obstacles.push_back({"obstacle", Vec3(40, -15, -46), Vec3(5, 5, 20), "blue"});
  write_text(corpus("scene") / "two_objects_obstacle.json", to_json(two).dump(1));
}

void demonstrations() {
  const Demonstration reach = short_demo("reaching/01.json", 12);
  const Demonstration push = short_demo("pushing_right/01.json", 12);
  write_text(corpus("demonstration") / "reaching.json", to_json(reach).dump());
  write_text(corpus("demonstration") / "pushing_right.json", to_json(push).dump(1));
  std::ostringstream csv;
  csv << "t,x,y,z,grip\n# a comment\n";
  for (const Sample& s : reach.samples)
    csv << s.t << ',' << s.hand.x() << ',' << s.hand.y() << ',' << s.hand.z() << ',' << s.grip
        << '\n';
  write_text(corpus("demonstration_csv") / "reaching.csv", csv.str());
  write_text(corpus("demonstration_csv") / "bare.csv", "0,30,-25,-20,0\n0.1,31,-25,-21,1\n");
}

void cameras() {
  write_text(corpus("camera") / "default.json", to_json(default_camera()).dump());
  write_text(corpus("camera") / "look_at.json",
             R"({"width": 64, "height": 48, "fx": 52.5, "fy": 52.5, "cx": 31.5, "cy": 23.5,)"
             R"( "position": [-10, 0, 45], "look_at": [45, 0, -46]})");
}

void models() {
  const Trajectory reach = trajectory_of(short_demo("reaching/01.json", 30));
  const Trajectory cycle = trajectory_of(short_demo("yoyo_cyclic/01.json", 30));
  DmpOptions dmp_options;
  write_text(corpus("library_models") / "dmp.json",
             Json{{"dmp", to_json(learn_dmp(reach, dmp_options))}}.dump());
  write_text(
      corpus("library_models") / "reproduction.json",
      Json{{"reproduction", to_json(learn_reproduction(reach))}, {"displacement", {0, 0, 15}}}
          .dump());
  write_text(corpus("library_models") / "rhythmic.json",
             Json{{"rhythmic", to_json(learn_rhythmic_dmp(cycle))},
                  {"cycles", 3},
                  {"coaching", {{"push_offset", {1, -2, 0}}}}}
                 .dump());
}

void audio() {
  Audio a;
  a.sample_rate = 8000;
  for (int i = 0; i < 160; ++i)
    a.samples.push_back(static_cast<std::int16_t>((i % 16) * 1000 - 8000));
  write_wav((corpus("wav") / "tone_8k.wav").string(), a);
  a.sample_rate = 16000;
  write_wav((corpus("wav") / "tone_16k.wav").string(), a);
}

void robots() {
  for (const char* name : {"isac", "dual_ur5e"}) {
    fs::copy_file(data_path(std::string("robot/") + name + ".urdf"),
                  corpus("urdf") / (std::string(name) + ".urdf"),
                  fs::copy_options::overwrite_existing);
    fs::copy_file(data_path(std::string("robot/") + name + ".json"),
                  corpus("robot_description") / (std::string(name) + ".json"),
                  fs::copy_options::overwrite_existing);
  }
}

void commands() {
  const char* sentences[] = {"push the box to the right",
                             "could you push the box to the left while avoiding obstacles",
                             "push the box to the right and push the ball to the left",
                             "grasp the ball",
                             "play the yo-yo motion",
                             "learn reaching the object",
                             "I will show you how to use the reaching the object behavior",
                             "That's the first demonstration",
                             "I am ready",
                             "Stop recording",
                             "That's the end of the demonstrations"};
  int n = 0;
  for (const char* s : sentences) write_text(corpus("command") / (std::to_string(++n) + ".txt"), s);
}

void skeletons() {
  const Demonstration demo = short_demo("reaching/01.json", 6);
  const auto poses = drive_skeleton(demo, RobotArmFrame{});
  TrackerNoise noise;
  StreamOptions options;
  write_kinect_csv(poses, noise, options, (corpus("skeleton_csv") / "reach.csv").string());
  write_azure_json(poses, noise, options, (corpus("azure_json") / "reach.json").string());
  write_bvh(poses, noise, options, (corpus("bvh") / "reach_zxy.bvh").string());
  options.bvh_order = "XYZ";
  options.bvh_unit_cm = 100;
  write_bvh(poses, noise, options, (corpus("bvh") / "reach_xyz_m.bvh").string());
}

wire::Bytes frame(std::uint16_t kind, const wire::Bytes& payload) {
  wire::Bytes out = {static_cast<std::uint8_t>(kind & 0xff), static_cast<std::uint8_t>(kind >> 8),
                     static_cast<std::uint8_t>(payload.size() & 0xff),
                     static_cast<std::uint8_t>(payload.size() >> 8)};
  out.insert(out.end(), payload.begin(), payload.end());
  return out;
}

void packets() {
  wire::ViaPointPacket via;
  via.op = wire::OpCode::move_right;
  for (std::size_t i = 0; i < wire::kPoints; ++i)
    via.points[i] = Vec3(30 + i * 0.1, -25, -20 - i * 0.2);
  const wire::DemonstrationPacket demo = wire::to_packet(short_demo("reaching/01.json", 40));
  wire::Bytes a = {0};
  const wire::Bytes via_bytes = wire::encode(via);
  a.insert(a.end(), via_bytes.begin(), via_bytes.end());
  write_bytes(corpus("wire") / "via_points.bin", a);
  wire::Bytes b = {1};
  const wire::Bytes demo_bytes = wire::encode(demo);
  b.insert(b.end(), demo_bytes.begin(), demo_bytes.end());
  write_bytes(corpus("wire") / "demonstration.bin", b);
  wire::Bytes stream = frame(1, via_bytes);
  const wire::Bytes second = frame(2, demo_bytes);
  stream.insert(stream.end(), second.begin(), second.end());
  const std::string command = "push the box to the right";
  const wire::Bytes third = frame(3, wire::Bytes(command.begin(), command.end()));
  stream.insert(stream.end(), third.begin(), third.end());
  write_bytes(corpus("bridge_frames") / "three_frames.bin", stream);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fuzz_make_seeds DIR\n";
    return 2;
  }
  g_root = argv[1];
  scenes();
  demonstrations();
  cameras();
  models();
  audio();
  robots();
  commands();
  skeletons();
  packets();
  return 0;
}

// The vision module on rendered RGB-D frames: what the camera sees of a scene is found again by
// colour (Appendix A, eqs 11-18), in the base frame, within a centimetre or so.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <random>

#include "core/error.h"
#include "perception/objects.h"

namespace cogil {
namespace {

Scene scene_3b() {  // Experiment 3B-1a-3: the box at location 1, an obstacle beside it
  Scene s;
  s.objects.push_back({"box", Vec3(40, -40, -46), Vec3(18, 18, 12), "yellow"});
  s.obstacles.push_back({"obstacle", Vec3(40, -15, -46), Vec3(10, 10, 20), "blue"});
  return s;
}

const SeenObject* find(const std::vector<SeenObject>& seen, const std::string& color) {
  for (const SeenObject& o : seen)
    if (o.color == color) return &o;
  return nullptr;
}

void expect_found(const std::vector<SeenObject>& seen, const Box& box, double tolerance) {
  const SeenObject* o = find(seen, box.color);
  ASSERT_NE(o, nullptr) << box.color;
  EXPECT_LT((o->position - box.position).norm(), tolerance)
      << box.color << " at " << o->position.transpose() << ", is at " << box.position.transpose();
  EXPECT_LT((o->size - box.size).cwiseAbs().maxCoeff(), tolerance)
      << box.color << " size " << o->size.transpose() << ", is " << box.size.transpose();
  // Eq 11's centre lies inside the box.
  EXPECT_TRUE((o->center.array() >= box.min_corner().array() - 0.5).all() &&
              (o->center.array() <= box.max_corner().array() + 0.5).all())
      << o->center.transpose();
}

TEST(Camera, APixelsRayAtItsDepthIsThePointSeenThere) {
  const Camera c = default_camera();
  EXPECT_NEAR((c.rotation.transpose() * c.rotation - Eigen::Matrix3d::Identity()).norm(), 0, 1e-12);
  for (const Vec3& p : {Vec3(40, -40, -46), Vec3(70, 25, -34), Vec3(55, 0, -46)}) {
    const Vec3 q = c.rotation.transpose() * (p - c.position);  // camera frame
    ASSERT_GT(q.z(), 0);
    const double u = c.fx * q.x() / q.z() + c.cx, v = c.fy * q.y() / q.z() + c.cy;
    EXPECT_LT((c.position + q.z() * c.ray(u, v) - p).norm(), 1e-9);
  }
  // The image's up is the world's up: a point above another is higher in the image.
  const Vec3 low(55, 0, -46), high(55, 0, -30);
  EXPECT_LT((c.rotation.transpose() * (high - c.position)).y(),
            (c.rotation.transpose() * (low - c.position)).y());
}

TEST(Perception, FindsTheTargetAndTheObstacleWhereTheyAre) {
  const Scene s = scene_3b();
  const RgbdFrame f = render(s, default_camera());
  const std::vector<SeenObject> seen = perceive(f, default_camera());
  ASSERT_EQ(seen.size(), 2u);
  expect_found(seen, s.objects[0], 1.0);
  expect_found(seen, s.obstacles[0], 1.0);
}

TEST(Perception, AnEmptyTableHasNoObjects) {
  EXPECT_TRUE(perceive(render(Scene{}, default_camera()), default_camera()).empty());
}

// Seeded random scenes: a box of random size and colour on the table, an obstacle beside it.
TEST(Perception, RandomScenesAreSeenWithinACentimetre) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> x(35, 75), y(-45, 45), side(8, 22), height(5, 20);
  const char* colors[] = {"yellow", "red", "green"};
  for (int i = 0; i < 12; ++i) {
    Scene s;
    s.table_z = -46 + std::uniform_real_distribution<double>(-5, 5)(rng);
    const Vec3 at(x(rng), y(rng), s.table_z);
    s.objects.push_back({"box", at, Vec3(side(rng), side(rng), height(rng)), colors[i % 3]});
    const double dy = (at.y() > 0 ? -1 : 1) * 30;  // beside it, toward the middle: not hidden
    s.obstacles.push_back({"obstacle", at + Vec3(0, dy, 0), Vec3(6, 6, 15), "blue"});
    const Camera c = default_camera();
    const std::vector<SeenObject> seen = perceive(render(s, c), c);
    SCOPED_TRACE("scene " + std::to_string(i));
    EXPECT_EQ(seen.size(), 2u);
    expect_found(seen, s.objects[0], 1.5);
    expect_found(seen, s.obstacles[0], 1.5);
  }
}

TEST(Perception, FramesGoThroughPngFilesUnchanged) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("cogil_perception_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const RgbdFrame f = render(scene_3b(), default_camera());
  write_frame(f, dir / "rgb.png", dir / "depth.png");
  const RgbdFrame back = read_frame(dir / "rgb.png", dir / "depth.png");
  EXPECT_EQ(cv::norm(f.rgb, back.rgb, cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(f.depth, back.depth, cv::NORM_INF), 0);
  // An 8-bit image where the depth belongs is bad input, named.
  cv::imwrite((dir / "gray.png").string(), cv::Mat(480, 640, CV_8UC1, cv::Scalar(3)));
  try {
    read_frame(dir / "rgb.png", dir / "gray.png");
    ADD_FAILURE() << "an 8-bit depth image was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gray.png"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_frame(dir / "missing.png", dir / "depth.png"), InputError);
  std::filesystem::remove_all(dir);
}

TEST(Perception, RejectsFramesThatDoNotFitTheCamera) {
  const RgbdFrame f = render(scene_3b(), default_camera());
  RgbdFrame small{f.rgb(cv::Rect(0, 0, 320, 240)).clone(), f.depth};
  EXPECT_THROW(perceive(small, default_camera()), InputError);
  Camera other = default_camera();
  other.width = 320;
  EXPECT_THROW(perceive(f, other), InputError);
}

TEST(Camera, ReadsLookAtOrARotationAndRejectsOthers) {
  const Json base = {
      {"width", 640}, {"height", 480},           {"fx", 525}, {"fy", 525}, {"cx", 319.5},
      {"cy", 239.5},  {"position", {-10, 0, 45}}};
  Json look = base;
  look["look_at"] = {55, 0, -46};
  const Camera a = parse_camera(JsonField(look, "camera.json"));
  EXPECT_LT((a.rotation - default_camera().rotation).norm(), 1e-12);
  const Camera b = parse_camera(JsonField(to_json(a), "camera.json"));  // written, read back
  EXPECT_LT((b.rotation - a.rotation).norm(), 1e-12);
  Json skew = to_json(a);
  skew["rotation"][0] = {1, 1, 0};
  try {
    parse_camera(JsonField(skew, "camera.json"));
    ADD_FAILURE() << "a skew matrix was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rotation"), std::string::npos) << e.what();
  }
  Json neither = base;
  EXPECT_THROW(parse_camera(JsonField(neither, "camera.json")), InputError);
  neither["fx"] = -1;
  neither["look_at"] = {55, 0, -46};
  EXPECT_THROW(parse_camera(JsonField(neither, "camera.json")), InputError);
}

}  // namespace
}  // namespace cogil

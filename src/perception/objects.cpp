#include "perception/objects.h"

#include <algorithm>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/files.h"

namespace cogil {

const std::vector<HueRange>& hue_ranges() {
  // Red wraps around 0; each range is closed.
  static const std::vector<HueRange> ranges{
      {"red", 0, 6},     {"orange", 8, 17},    {"yellow", 20, 36}, {"green", 45, 85},
      {"blue", 95, 130}, {"purple", 140, 165}, {"red", 172, 180}};
  return ranges;
}

namespace {

void check(const RgbdFrame& f, const Camera& c, const std::string& where) {
  if (f.rgb.empty() || f.depth.empty()) throw_input_error(where, "", "", "has an empty image");
  if (f.rgb.type() != CV_8UC3) throw_input_error(where, "rgb", "", "is not an 8-bit colour image");
  if (f.depth.type() != CV_16UC1)
    throw_input_error(where, "depth", "", "is not a 16-bit single-channel image (mm)");
  if (f.rgb.size() != f.depth.size())
    throw_input_error(where, "depth",
                      std::to_string(f.depth.cols) + "x" + std::to_string(f.depth.rows),
                      "differs from the colour image's " + std::to_string(f.rgb.cols) + "x" +
                          std::to_string(f.rgb.rows));
  if (f.rgb.cols != c.width || f.rgb.rows != c.height)
    throw_input_error(where, "camera", std::to_string(c.width) + "x" + std::to_string(c.height),
                      "differs from the images' " + std::to_string(f.rgb.cols) + "x" +
                          std::to_string(f.rgb.rows));
}

}  // namespace

std::vector<SeenObject> perceive(const RgbdFrame& frame, const Camera& camera,
                                 const PerceptionOptions& options, const std::string& where) {
  check(frame, camera, where);
  cv::Mat hsv;
  cv::cvtColor(frame.rgb, hsv, cv::COLOR_BGR2HSV);
  std::vector<std::string> colors;
  for (const HueRange& r : hue_ranges())
    if (std::find(colors.begin(), colors.end(), r.color) == colors.end()) colors.push_back(r.color);
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3));
  std::vector<SeenObject> seen;
  for (const std::string& color : colors) {
    cv::Mat mask = cv::Mat::zeros(hsv.size(), CV_8UC1), part;
    for (const HueRange& r : hue_ranges()) {
      if (r.color != color) continue;
      cv::inRange(hsv, cv::Scalar(r.lo, options.min_saturation, options.min_value),
                  cv::Scalar(r.hi, 255, 255), part);
      mask |= part;
    }
    cv::morphologyEx(mask, mask, cv::MORPH_OPEN, kernel);
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
    std::vector<SeenObject> regions(n);
    std::vector<Vec3> sums(n, Vec3::Zero());
    for (int v = 0; v < labels.rows; ++v)
      for (int u = 0; u < labels.cols; ++u) {
        const int l = labels.at<int>(v, u);
        const double z = frame.depth.at<uint16_t>(v, u) / 10.0;  // cm
        if (l == 0 || z <= 0 || z > options.max_depth) continue;
        const Vec3 p = camera.position + z * camera.ray(u, v);  // eq 12
        SeenObject& o = regions[l];
        if (o.pixels == 0) o.min = o.max = p;
        o.min = o.min.cwiseMin(p);  // eqs 13-18
        o.max = o.max.cwiseMax(p);
        sums[l] += p;
        ++o.pixels;
      }
    for (int l = 1; l < n; ++l) {
      SeenObject& o = regions[l];
      if (o.pixels < options.min_pixels) continue;
      o.color = color;
      o.center = sums[l] / o.pixels;  // eq 11
      o.size = o.max - o.min;
      o.position = Vec3((o.min.x() + o.max.x()) / 2, (o.min.y() + o.max.y()) / 2, o.min.z());
      seen.push_back(o);
    }
  }
  std::sort(seen.begin(), seen.end(),
            [](const SeenObject& a, const SeenObject& b) { return a.pixels > b.pixels; });
  return seen;
}

RgbdFrame read_frame(const std::string& rgb_png, const std::string& depth_png) {
  for (const std::string& path : {rgb_png, depth_png})
    if (!std::filesystem::is_regular_file(path))
      throw_input_error(path, "", "", "is not a readable file");
  RgbdFrame f{cv::imread(rgb_png, cv::IMREAD_COLOR), cv::imread(depth_png, cv::IMREAD_UNCHANGED)};
  if (f.rgb.empty()) throw_input_error(rgb_png, "", "", "is not an image OpenCV can read");
  if (f.depth.empty()) throw_input_error(depth_png, "", "", "is not an image OpenCV can read");
  if (f.depth.type() != CV_16UC1)
    throw_input_error(depth_png, "", "", "is not a 16-bit single-channel depth image (mm)");
  return f;
}

void write_frame(const RgbdFrame& frame, const std::string& rgb_png, const std::string& depth_png) {
  if (!cv::imwrite(rgb_png, frame.rgb)) throw std::runtime_error("cannot write " + rgb_png);
  if (!cv::imwrite(depth_png, frame.depth)) throw std::runtime_error("cannot write " + depth_png);
}

Json to_json(const SeenObject& o) {
  return {{"color", o.color},        {"position", to_json(o.position)},
          {"size", to_json(o.size)}, {"center", to_json(o.center)},
          {"min", to_json(o.min)},   {"max", to_json(o.max)},
          {"pixels", o.pixels}};
}

Scene to_scene(const std::vector<SeenObject>& seen, double table_z) {
  Scene scene;
  bool target = false;
  for (const SeenObject& o : seen) {
    Box box{"", o.position, o.size, o.color};
    if (o.color == "blue") {
      const std::size_t n = scene.obstacles.size();
      box.name = n == 0 ? "obstacle" : "obstacle " + std::to_string(n + 1);
      scene.obstacles.push_back(box);
      continue;
    }
    box.name = o.color == "yellow" && !target ? "box" : o.color + " object";
    target = target || box.name == "box";
    scene.objects.push_back(box);
  }
  scene.table_z = table_z;
  if (!seen.empty()) {
    scene.table_z = seen.front().position.z();
    for (const SeenObject& o : seen) scene.table_z = std::min(scene.table_z, o.position.z());
  }
  return scene;
}

}  // namespace cogil

#include "perception/render.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace cogil {

cv::Vec3b color_bgr(const std::string& color) {
  if (color == "yellow") return {20, 210, 230};
  if (color == "blue") return {200, 60, 20};
  if (color == "red") return {30, 30, 200};
  if (color == "green") return {40, 170, 40};
  if (color == "orange") return {20, 120, 240};
  if (color == "purple") return {150, 40, 120};
  return {140, 140, 140};
}

namespace {

struct Surface {
  Vec3 lo, hi;  // an axis-aligned box (the table is a thin one)
  cv::Vec3b color;
};

// Slab test: the nearest entry t > 0 of the ray o + t d into the box, and the entry face's normal.
bool hit(const Surface& s, const Vec3& o, const Vec3& d, double& t, Vec3& normal) {
  double near = 0, far = std::numeric_limits<double>::infinity();
  int axis = -1;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (o[i] < s.lo[i] || o[i] > s.hi[i]) return false;
      continue;
    }
    double t0 = (s.lo[i] - o[i]) / d[i], t1 = (s.hi[i] - o[i]) / d[i];
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > near) near = t0, axis = i;
    far = std::min(far, t1);
    if (near > far) return false;
  }
  if (axis < 0) return false;  // the camera is inside the box
  t = near;
  normal = Vec3::Zero();
  normal[axis] = d[axis] > 0 ? -1 : 1;
  return true;
}

}  // namespace

RgbdFrame render(const Scene& scene, const Camera& camera) {
  std::vector<Surface> surfaces;
  // The table: 1 m deep from 5 cm in front of the body, 2.4 m wide, 4 cm thick, light grey.
  surfaces.push_back(
      {Vec3(5, -120, scene.table_z - 4), Vec3(105, 120, scene.table_z), cv::Vec3b(170, 170, 170)});
  for (const auto* boxes : {&scene.objects, &scene.obstacles})
    for (const Box& b : *boxes)
      surfaces.push_back({b.min_corner(), b.max_corner(), color_bgr(b.color)});
  const Vec3 light = Vec3(-0.3, 0.2, 1).normalized();
  RgbdFrame f{cv::Mat(camera.height, camera.width, CV_8UC3, cv::Scalar(25, 25, 25)),
              cv::Mat::zeros(camera.height, camera.width, CV_16UC1)};
  for (int v = 0; v < camera.height; ++v)
    for (int u = 0; u < camera.width; ++u) {
      const Vec3 d = camera.ray(u, v);  // camera z = 1: t is the depth in cm
      double best = std::numeric_limits<double>::infinity();
      const Surface* seen = nullptr;
      Vec3 normal;
      for (const Surface& s : surfaces) {
        double t;
        Vec3 n;
        if (hit(s, camera.position, d, t, n) && t < best) best = t, seen = &s, normal = n;
      }
      if (!seen || best * 10 > 65535) continue;
      const double shade = 0.45 + 0.55 * std::max(0.0, normal.dot(light));
      cv::Vec3b c = seen->color;
      for (int k = 0; k < 3; ++k) c[k] = cv::saturate_cast<uchar>(c[k] * shade);
      f.rgb.at<cv::Vec3b>(v, u) = c;
      f.depth.at<uint16_t>(v, u) = static_cast<uint16_t>(std::lround(best * 10));
    }
  return f;
}

}  // namespace cogil

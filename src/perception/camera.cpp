#include "perception/camera.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>

#include "core/error.h"

namespace cogil {

Vec3 Camera::ray(double u, double v) const {
  return rotation * Vec3((u - cx) / fx, (v - cy) / fy, 1.0);
}

Camera looking_at(const Vec3& position, const Vec3& target) {
  Camera c;
  c.position = position;
  const Vec3 z = (target - position).normalized();
  Vec3 x = z.cross(Vec3::UnitZ());  // image right: level with the table
  if (x.norm() < 1e-9) x = Vec3::UnitY();
  x.normalize();
  c.rotation.col(0) = x;
  c.rotation.col(1) = z.cross(x);  // image down
  c.rotation.col(2) = z;
  return c;
}

Camera default_camera() {
  return looking_at(Vec3(-10, 0, 45), Vec3(55, 0, -46));
}

Camera parse_camera(const JsonField& f) {
  Camera c;
  c.width = f.at("width").integer();
  c.height = f.at("height").integer();
  if (c.width <= 0 || c.height <= 0 || c.width > 8192 || c.height > 8192)
    f.fail("width and height must be 1 ... 8192 pixels");
  c.fx = f.at("fx").number();
  c.fy = f.at("fy").number();
  if (c.fx <= 0) f.at("fx").fail("must be positive");
  if (c.fy <= 0) f.at("fy").fail("must be positive");
  c.cx = f.at("cx").number();
  c.cy = f.at("cy").number();
  c.position = f.at("position").vec3();
  if (const auto rows = f.find("rotation")) {
    if (rows->size() != 3) rows->fail("must be 3 rows");
    for (int i = 0; i < 3; ++i) c.rotation.row(i) = rows->at(i).vec3().transpose();
    const double off = (c.rotation.transpose() * c.rotation - Eigen::Matrix3d::Identity()).norm();
    if (off > 1e-3 || c.rotation.determinant() < 0) rows->fail("is not a rotation matrix");
  } else {
    const Vec3 target = f.at("look_at").vec3();
    if ((target - c.position).norm() < 1e-9) f.at("look_at").fail("is the camera's position");
    const Camera looking = looking_at(c.position, target);
    c.rotation = looking.rotation;
  }
  return c;
}

Camera read_camera(const std::string& path) {
  const Json json = read_json_file(path);
  return parse_camera(JsonField(json, path));
}

Json to_json(const Camera& c) {
  Json rows = Json::array();
  for (int i = 0; i < 3; ++i)
    rows.push_back({c.rotation(i, 0), c.rotation(i, 1), c.rotation(i, 2)});
  return {{"width", c.width},
          {"height", c.height},
          {"fx", c.fx},
          {"fy", c.fy},
          {"cx", c.cx},
          {"cy", c.cy},
          {"position", {c.position.x(), c.position.y(), c.position.z()}},
          {"rotation", rows},
          {"units",
           "cm; rotation: rows of the matrix whose columns are the camera's x (right), y (down) "
           "and z (view) axes in the base frame"}};
}

}  // namespace cogil

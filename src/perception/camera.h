// perception: the RGB-D camera of the seed's vision module (a Kinect above and behind ISAC's
// hands): a pinhole with its pose in the robot base frame (cm), OpenCV's axes (x right, y down,
// z along the view).
#pragma once

#include <string>

#include "core/json_field.h"
#include "core/types.h"

namespace cogil {

struct Camera {
  int width = 640, height = 480;                           // pixels
  double fx = 525, fy = 525, cx = 319.5, cy = 239.5;       // pixels (Kinect's colour camera)
  Vec3 position = Vec3(-10, 0, 45);                        // cm, base frame
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // camera axes in the base frame

  // The base-frame direction of pixel (u, v) scaled so that its camera z is 1: a point at depth
  // z (cm along the view) is position + z * ray(u, v).
  Vec3 ray(double u, double v) const;
};

// Looking from `position` at `target` with the image's up toward the base frame's +z.
Camera looking_at(const Vec3& position, const Vec3& target);
// Above and behind the hands, looking at the middle of the table.
Camera default_camera();

// {"width", "height", "fx", "fy", "cx", "cy", "position": [x, y, z] cm, and "rotation" (the 3 rows
// of the matrix whose columns are the camera's axes in the base frame) or "look_at": [x, y, z]}.
// InputError naming the field.
Camera parse_camera(const JsonField& json);
Camera read_camera(const std::string& path);
Json to_json(const Camera& camera);

}  // namespace cogil

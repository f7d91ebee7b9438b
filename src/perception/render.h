// perception: a camera view of a scene (the RGB-D frame the seed's Kinect gave its vision module),
// ray-cast: the table top, the objects and the obstacles as boxes in their named colours, lit from
// above. Depth is along the camera's view axis, 16-bit millimetres, 0 where nothing is hit.
#pragma once

#include <opencv2/core.hpp>

#include "perception/camera.h"

namespace cogil {

struct RgbdFrame {
  cv::Mat rgb;    // CV_8UC3, OpenCV's BGR order
  cv::Mat depth;  // CV_16UC1, mm
};

// The colours a box may be named ("yellow", "blue", "red", "green", "orange", "purple"; anything
// else renders grey and is not detected); BGR.
cv::Vec3b color_bgr(const std::string& color);

RgbdFrame render(const Scene& scene, const Camera& camera);

}  // namespace cogil

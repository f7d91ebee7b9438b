// perception: object tracking by colour (Appendix A, eqs 11-18). The pixels of a colour in HSV,
// split into connected regions, each back-projected through the depth image into the base frame;
// a region's centre is the mean of its points (eq 11), its edges their minima and maxima (13-18).
#pragma once

#include <string>
#include <vector>

#include "perception/render.h"

namespace cogil {

struct SeenObject {
  std::string color;
  Vec3 center = Vec3::Zero();    // eq 11: mean of the region's points (cm, base frame)
  Vec3 min = Vec3::Zero();       // eqs 13, 15, 17
  Vec3 max = Vec3::Zero();       // eqs 14, 16, 18
  Vec3 position = Vec3::Zero();  // the scene's convention: footprint centre on its lowest point
  Vec3 size = Vec3::Zero();      // max - min
  int pixels = 0;
};

struct PerceptionOptions {
  int min_pixels = 40;                       // smaller regions are noise
  int min_saturation = 100, min_value = 60;  // of 255: grey table, dark background excluded
  double max_depth = 400;                    // cm: farther returns are not on the table
};

// The colours looked for, with their hue ranges (OpenCV's 0-180 scale).
struct HueRange {
  const char* color;
  int lo, hi;
};
const std::vector<HueRange>& hue_ranges();

// InputError (naming `where`) when the images are empty, of different sizes, not 8-bit BGR and
// 16-bit depth, or not of the camera's size.
std::vector<SeenObject> perceive(const RgbdFrame& frame, const Camera& camera,
                                 const PerceptionOptions& options = {},
                                 const std::string& where = "frame");

// Reads a colour PNG and a 16-bit depth PNG (InputError naming the file).
RgbdFrame read_frame(const std::string& rgb_png, const std::string& depth_png);
void write_frame(const RgbdFrame& frame, const std::string& rgb_png, const std::string& depth_png);

Json to_json(const SeenObject& object);

// The scene the seed's vision module gave the STM: the yellow object is the target "box" (the
// first, largest, if several), blue ones are obstacles ("obstacle", "obstacle 2", ...), others are
// objects named by colour ("red object"). The table is at the lowest object's base (table_z when
// nothing is seen).
Scene to_scene(const std::vector<SeenObject>& seen, double table_z = -46);

}  // namespace cogil

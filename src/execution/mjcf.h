// execution (internal): the generated MJCF and the meaning of each of its geoms.
#pragma once

#include <string>
#include <vector>

#include "execution/world.h"

namespace cogil::detail {

struct MjcfGeom {
  std::string name;  // the MJCF name
  GeomRole role = GeomRole::robot;
  std::string label;  // what reports call it
};

struct Mjcf {
  std::string xml;
  std::vector<MjcfGeom> geoms;
};

Mjcf build_mjcf(const RobotModel& robot, const Scene& scene, const Box& target,
                const WorldOptions& options);

// "right_j3", "right_m3", "right_tool": the MJCF names of an arm's parts (joint 1..6).
std::string part_name(Arm arm, const char* part, int joint = 0);

}  // namespace cogil::detail

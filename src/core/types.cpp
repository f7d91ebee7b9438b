#include "core/types.h"

namespace cogil {

const char* to_string(Arm arm) {
  return arm == Arm::right ? "right" : "left";
}

std::optional<Arm> arm_from_string(std::string_view text) {
  if (text == "right") return Arm::right;
  if (text == "left") return Arm::left;
  return std::nullopt;
}

const char* to_string(Direction d) {
  switch (d) {
    case Direction::right:
      return "right";
    case Direction::left:
      return "left";
    case Direction::forward:
      return "forward";
    case Direction::backward:
      return "backward";
    case Direction::none:
      break;
  }
  return "";
}

std::optional<Direction> direction_from_string(std::string_view text) {
  for (Direction d : {Direction::none, Direction::right, Direction::left, Direction::forward,
                      Direction::backward})
    if (text == to_string(d)) return d;
  return std::nullopt;
}

Vec3 direction_vector(Direction d) {
  switch (d) {
    case Direction::right:
      return -Vec3::UnitY();
    case Direction::left:
      return Vec3::UnitY();
    case Direction::forward:
      return Vec3::UnitX();
    case Direction::backward:
      return -Vec3::UnitX();
    case Direction::none:
      break;
  }
  return Vec3::Zero();
}

bool overlaps(const Box& a, const Box& b) {
  const Vec3 lo = a.min_corner().cwiseMax(b.min_corner());
  const Vec3 hi = a.max_corner().cwiseMin(b.max_corner());
  return (hi - lo).minCoeff() > 1e-9;
}

const Box* Scene::find_object(std::string_view name) const {
  for (const Box& box : objects)
    if (box.name == name) return &box;
  return nullptr;
}

}  // namespace cogil

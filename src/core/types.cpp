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

#include "primitives/gripper.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace cogil {

Trajectory gripper_motion(const Vec3& position, bool close, double duration, double dt) {
  if (!(duration > 0))
    throw_input_error("gripper", "duration", std::to_string(duration), "is not positive");
  if (!(dt > 0)) throw_input_error("gripper", "dt", std::to_string(dt), "is not positive");
  const auto steps = static_cast<std::size_t>(std::max(1.0, std::round(duration / dt)));
  Trajectory out;
  out.reserve(steps + 1);
  for (std::size_t k = 0; k <= steps; ++k) {
    const double s = static_cast<double>(k) / static_cast<double>(steps);
    const double closed = s * s * s * (10 - 15 * s + 6 * s * s);
    out.push_back(duration * s, position, close ? closed : 1 - closed);
  }
  return out;
}

}  // namespace cogil

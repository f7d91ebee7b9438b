// primitives: obstacle avoidance by an impedance field around boxes: the potential-field DMP
// (eq 73, Appendix B) and the plain potential field of Table 5.
#pragma once

#include <span>

#include "primitives/dmp.h"

namespace cogil {

// An axis-aligned box obstacle: centre and full extents, cm.
struct BoxObstacle {
  Vec3 centre = Vec3::Zero();
  Vec3 size = Vec3::Zero();
};
BoxObstacle box_obstacle(const Box& box);  // from core's footprint-anchored Box

// Signed distance from p to the box surface (negative inside) and the outward unit normal there.
double surface_distance(const BoxObstacle& box, const Vec3& p, Vec3* normal = nullptr);
// Does the segment a-b pass through the box grown by `margin` on every side?
bool segment_hits(const BoxObstacle& box, double margin, const Vec3& a, const Vec3& b);

// Appendix B with a box: d - r becomes the distance D to the box surface.
struct ImpedanceField {
  double area = 12.0;      // cm: the impedance area D < area (eq B.20)
  double clearance = 4.0;  // cm: the box is "between" y and g when segment y-g passes within it (B.21)
  double alpha = 400.0;    // centrifugal gain (eq B.23), cm^3
  double beta = 400.0;     // tangential gain (eq B.24), cm^3
  double gamma = 1.0;      // g_impedance = gamma F (eq B.25)
  double min_distance = 0.5;  // cm: floor on D in 1 / D^2
  double max_shift = 80.0;    // cm: cap on |g_impedance|

  void validate(const std::string& where) const;
};

// g_impedance (eqs B.19-B.25) summed over the obstacles: for each one with D < area that lies
// between y and g, F = (alpha n + beta t) (1/D^2 - 1/area^2), n the outward (centrifugal)
// direction, t the unit tangent toward the goal (the part of g - y across n; if none, of the
// velocity; if none, of +z, i.e. over the obstacle). Subtracting 1/area^2 makes the field vanish
// continuously at the edge of the impedance area.
Vec3 goal_impedance(const ImpedanceField& field, std::span<const BoxObstacle> obstacles,
                    const Vec3& y, const Vec3& velocity, const Vec3& goal);

// Eq 73 and eqs B.26-B.29: every step uses g_temp = g + g_impedance(y(k)); f keeps the
// demonstration's shape. spec.duration 0 means 2 tau here: the detour needs time to settle.
Trajectory rollout_avoiding(const Dmp& dmp, const RolloutSpec& spec,
                            std::span<const BoxObstacle> obstacles,
                            const ImpedanceField& field = {});

// Table 5 (internal 0, post 2): the attractor of eqs 66-67 (attractive potential) with the same
// impedance field (repulsive potential); shifting the goal by g_imp adds the force
// alpha_z beta_z g_imp / tau^2 to the acceleration.
Trajectory potential_field(const RolloutSpec& spec, std::span<const BoxObstacle> obstacles,
                           const ImpedanceField& field = {}, const SpringDamper& gains = {});

Json to_json(const ImpedanceField& field);
ImpedanceField parse_impedance_field(const JsonField& field);

}  // namespace cogil

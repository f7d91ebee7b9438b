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

// Appendix B with a box: d - r becomes the distance D to the box surface. (Appendix B numbers its
// equations 19-29 anew; they are B.19-B.29 here.)
struct ImpedanceField {
  double area = 12.0;  // cm: the impedance area D < area (eq B.20)
  // cm: the box is "between" y and g when the segment y-g passes within this of it (eq B.21)
  double clearance = 4.0;
  double alpha = 16.0;        // centrifugal gain (eq B.23), cm^2
  double beta = 16.0;         // tangential gain (eq B.24), cm^2
  double gamma = 1.0;         // g_impedance = gamma F (eq B.25)
  double min_distance = 0.5;  // cm: floor on D in 1 / D^2
  double max_shift = 3.0;     // cap on |g_impedance| / |g - y|
  double lookahead = 0.1;     // s: D is the least distance of the path y -> y + lookahead y'

  void validate(const std::string& where) const;
};

// g_impedance (eqs B.19-B.25) summed over the obstacles. For each one with D < area (eq B.20)
// that lies between y and g (eq B.21),
//   F = (alpha n + beta t) (1/D^2 - 1/area^2) |g - y|,   g_impedance = gamma F,
// n the outward (centrifugal) direction; t the unit tangent: the part of the velocity across n
// (keep sliding the way the hand already goes, so the "+-" of eq B.22 cannot flip from step to
// step), else the part of g - y across n, else of +z (over the obstacle). Three changes to eqs
// B.20-24, written down here: subtracting 1/area^2 makes the field vanish continuously at the
// edge of the impedance area; the factor |g - y| keeps the deflection in proportion to the
// spring's pull toward g, so one set of gains serves reaches of any length (the centrifugal part
// balances the pull at D = 1 / sqrt(1/alpha + 1/area^2), 3.8 cm by default); D is the least
// distance along the predicted path y -> y + lookahead y', because the moved goal acts through
// the spring with a delay and a fast hand must be deflected earlier.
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

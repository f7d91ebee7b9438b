// primitives: the rhythmic DMP (eqs 19-22): a periodic forcing term around an anchor y_m.
#pragma once

#include "primitives/lwr.h"
#include "primitives/spring_damper.h"
#include "primitives/trajectory.h"

namespace cogil {

// tau z' = alpha_z (beta_z (y_m - y) - z) + f,  tau y' = z,  f = r F(phi)  (eqs 19-21, written
// like eqs 71-72: f drives z), with phase phi = phi_0 + t / tau, tau = period / (2 pi), and F an
// LWR over phi with von Mises basis functions (the smooth periodic form of eq 22's mod(phi, 2 pi)).
// The forcing term is periodic in t, so every rollout keeps the period it is given; r scales the
// oscillation about the anchor.
struct RhythmicDmp {
  SpringDamper gains;
  Lwr forcing;                       // F(phi), von Mises
  double period = 1.0;               // demonstrated period, s
  Vec3 anchor = Vec3::Zero();        // demonstrated y_m: the cycle's mean
  Vec3 start_offset = Vec3::Zero();  // demonstrated y(0) - y_m
  Vec3 start_z = Vec3::Zero();       // demonstrated z(0) = dy/dphi at phi = 0

  void validate(const std::string& where) const;
};

struct RhythmicOptions {
  SpringDamper gains;
  int basis_count = 25;
  double overlap = 0.5;
  LwrFit fit;
};

// From one cycle of a periodic demonstration: its last point closes the cycle (equals the first).
RhythmicDmp learn_rhythmic_dmp(const Trajectory& one_cycle, const RhythmicOptions& options = {});

struct RhythmicSpec {
  Vec3 anchor = Vec3::Zero();
  double period = 1.0;     // s: the frequency parameter
  double amplitude = 1.0;  // r: 1 reproduces the demonstrated amplitude
  double dt = 0.01;
  double duration = 0.0;  // s; 0 means one period
  double gripper = 0.0;
};
// The demonstrated anchor and period.
RhythmicSpec demonstrated_spec(const RhythmicDmp& dmp);

// Starts on the demonstrated limit cycle (scaled by r), so no transient disturbs the first cycle.
Trajectory rollout(const RhythmicDmp& dmp, const RhythmicSpec& spec);

Json to_json(const RhythmicDmp& dmp);
RhythmicDmp parse_rhythmic_dmp(const JsonField& field);

}  // namespace cogil

// learning: physical coaching (Experiment 1B): a Gaussian over the successful pushing points.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/expected.h"
#include "core/types.h"

namespace cogil {

// One coached push: where the robot's hand met the object, and whether the push worked.
struct PushAttempt {
  Vec3 point = Vec3::Zero();
  bool success = false;
};

// Fig 64's Gaussian model of the successful points.
struct PushPointModel {
  Vec3 mean = Vec3::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // sample covariance (divides by n - 1)
  Vec3 offset = Vec3::Zero();  // mean minus the object's centre: the learned push point offset
  std::size_t successes = 0, failures = 0;

  // Where to push an object (Exp 1B: "{xc - 1.73, yc +- 60, zc - 15.20}" relative to the centre).
  Vec3 push_point(const Box& object) const { return object.centre() + offset; }
};

// Fits the Gaussian to the successful attempts; `object` is where the coached object stood
// (its centre is Box::centre(), halfway up). None, and why, with fewer than two successes.
Expected<PushPointModel> fit_push_points(const std::vector<PushAttempt>& attempts,
                                         const Box& object);

}  // namespace cogil

#include "learning/coaching.h"

#include "core/error.h"

namespace cogil {

Expected<PushPointModel> fit_push_points(const std::vector<PushAttempt>& attempts,
                                         const Box& object) {
  PushPointModel model;
  std::vector<Vec3> good;
  for (const PushAttempt& a : attempts) {
    if (a.success)
      good.push_back(a.point);
    else
      ++model.failures;
  }
  model.successes = good.size();
  if (good.size() < 2)
    return Unexpected{input_error_text("push attempts", "success",
                                       std::to_string(good.size()) + " successful",
                                       "are too few to fit a Gaussian (need at least 2)")};
  for (const Vec3& p : good) model.mean += p;
  model.mean /= static_cast<double>(good.size());
  for (const Vec3& p : good) model.covariance += (p - model.mean) * (p - model.mean).transpose();
  model.covariance /= static_cast<double>(good.size() - 1);
  model.offset = model.mean - object.centre();
  return model;
}

}  // namespace cogil

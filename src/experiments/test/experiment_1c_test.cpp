#include "experiments/experiment_1c.h"

#include <gtest/gtest.h>

#include "robot/test/robot_test_util.h"

namespace cogil {
namespace {

// Table 16's eight cases: errors of a few cm without the compensator, under 10% of it with.
TEST(Compensator, Experiment1cLeavesLittleOfTheError) {
  const CompensatorExperiment e = experiment_1c(test::isac());
  ASSERT_EQ(e.cases.size(), 8u);
  for (const CompensatorCase& c : e.cases) {
    EXPECT_GT(c.error_without, 1.0) << c.id;
    EXPECT_LT(c.error_without, 8.0) << c.id;
    EXPECT_LT(c.error_with, c.error_without) << c.id;
  }
  EXPECT_LT(e.ratio(), 0.10) << "without " << e.mean_without << " with " << e.mean_with;
  EXPECT_EQ(to_json(e)["rows"].size(), 8u);
}

}  // namespace
}  // namespace cogil

#include <gtest/gtest.h>

#include "core/error.h"
#include "primitives/potential_field.h"
#include "primitives/reproduction.h"
#include "primitives/rhythmic_dmp.h"
#include "test_demos.h"

namespace cogil {
namespace {

// Through text, as the behavior library stores models.
Json through_text(const Json& json) {
  return Json::parse(json.dump());
}

void expect_same(const Trajectory& a, const Trajectory& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a.points[i], b.points[i]) << i;
}

std::string error_of(const std::function<void()>& parse) {
  try {
    parse();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Json, DmpRoundTripGivesIdenticalRollouts) {
  const Dmp dmp = learn_dmp(testing::reach_demo());
  const Json text = through_text(to_json(dmp));
  const Dmp back = parse_dmp(JsonField(text, "library"));
  RolloutSpec spec = demonstrated_spec(dmp);
  spec.goal += Vec3(3, 4, 5);
  expect_same(rollout(dmp, spec), rollout(back, spec));
  const BoxObstacle box{position_at(testing::reach_demo(), 1.0), {8, 8, 8}};
  const ImpedanceField field =
      parse_impedance_field(JsonField(through_text(to_json(ImpedanceField{})), "f"));
  expect_same(rollout_avoiding(dmp, spec, {&box, 1}),
              rollout_avoiding(back, spec, {&box, 1}, field));
}

TEST(Json, AttractorRoundTrip) {
  const Dmp spring = attractor({30, 7}, 0.5);
  const Dmp back = parse_dmp(JsonField(through_text(to_json(spring)), "library"));
  RolloutSpec spec;
  spec.goal = {10, 20, 30};
  spec.tau = 0.5;
  expect_same(rollout(spring, spec), rollout(back, spec));
}

TEST(Json, RhythmicAndReproductionRoundTrip) {
  const RhythmicDmp rhythmic = learn_rhythmic_dmp(testing::cycle_demo());
  const RhythmicDmp rhythmic_back =
      parse_rhythmic_dmp(JsonField(through_text(to_json(rhythmic)), "library"));
  RhythmicSpec spec = demonstrated_spec(rhythmic);
  spec.duration = 3;
  expect_same(rollout(rhythmic, spec), rollout(rhythmic_back, spec));

  const Reproduction same = learn_reproduction(testing::reach_demo());
  const Reproduction same_back = parse_reproduction(JsonField(through_text(to_json(same)), "lib"));
  expect_same(reproduce(same), reproduce(same_back));

  const Trajectory t = reproduce(same);
  expect_same(t, parse_trajectory(JsonField(through_text(to_json(t)), "t")));
}

TEST(Json, ErrorsNameTheField) {
  const Json good = to_json(learn_dmp(testing::reach_demo()));
  Json bad = good;
  bad["forcing"]["widths"][2] = -1;
  EXPECT_NE(error_of([&] { parse_dmp(JsonField(bad, "lib.db")); }).find("widths[2]"),
            std::string::npos);
  bad = good;
  bad.erase("alpha_x");
  EXPECT_NE(error_of([&] { parse_dmp(JsonField(bad, "lib.db")); }).find("alpha_x"),
            std::string::npos);
  bad = good;
  bad["gains"]["beta_z"] = 100;
  EXPECT_NE(error_of([&] { parse_dmp(JsonField(bad, "lib.db")); }).find("beta_z"),
            std::string::npos);
  bad = good;
  bad["forcing"]["offsets"].erase(0);
  EXPECT_NE(error_of([&] { parse_dmp(JsonField(bad, "lib.db")); }).find("offsets"),
            std::string::npos);
  bad = good;
  bad["type"] = "rhythmic_dmp";
  EXPECT_NE(error_of([&] { parse_dmp(JsonField(bad, "lib.db")); }).find("type"), std::string::npos);
  bad = good;
  bad["forcing"]["kind"] = "box";
  EXPECT_NE(error_of([&] { parse_dmp(JsonField(bad, "lib.db")); }).find("kind"), std::string::npos);
}

}  // namespace
}  // namespace cogil

#include "core/features.h"

#include <gtest/gtest.h>

#include "core/expected.h"
#include "core/types.h"

namespace cogil {
namespace {

TEST(Features, Table1NumbersRoundTrip) {
  for (int v : {0, 1, 2, 3, 4, 999}) EXPECT_EQ(to_int(*condition_from_int(v)), v);
  for (int v : {0, 1, 2, 3}) EXPECT_EQ(to_int(*internal_from_int(v)), v);
  for (int v : {-1, 5, 998}) EXPECT_FALSE(condition_from_int(v)) << v;
  for (int v : {-1, 4}) EXPECT_FALSE(internal_from_int(v)) << v;
  EXPECT_EQ(to_string(table1(1, 0, 3)), "{1, 0, 3}");
  EXPECT_EQ(features_json(table1(3, 1, 3)), Json({{"pre", 3}, {"internal", 1}, {"post", 3}}));
}

TEST(Features, OutsideDataNamesWhereAndTheValue) {
  try {
    parse_condition(7, "lib.db behavior 'x'", "pre");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("lib.db behavior 'x': pre: 7"), std::string::npos);
  }
  EXPECT_THROW(parse_internal(9, "f", "internal"), InputError);
  EXPECT_THROW(table1(0, 9, 1), std::logic_error);  // a programming error, not bad input
}

TEST(Directions, NamesAndVectorsAgree) {
  for (Direction d : {Direction::right, Direction::left, Direction::forward, Direction::backward}) {
    EXPECT_EQ(direction_from_string(to_string(d)), d);
    EXPECT_DOUBLE_EQ(direction_vector(d).norm(), 1.0);
  }
  EXPECT_EQ(direction_vector(Direction::right), -direction_vector(Direction::left));
  EXPECT_EQ(direction_from_string(""), Direction::none);
  EXPECT_FALSE(direction_from_string("up"));
}

TEST(Expected, HoldsAValueOrItsReason) {
  const Expected<int> good = 3;
  ASSERT_TRUE(good);
  EXPECT_EQ(*good, 3);
  EXPECT_EQ(good.error(), "");
  Expected<int> bad = Unexpected{"f: x: 2 is too few"};
  EXPECT_FALSE(bad);
  EXPECT_EQ(bad.error(), "f: x: 2 is too few");
  EXPECT_THROW(bad.value(), std::logic_error);  // misuse
  try {
    std::move(bad).value_or_throw();
    FAIL();
  } catch (const InputError& e) {  // a caller that treats the failure as bad input
    EXPECT_STREQ(e.what(), "f: x: 2 is too few");
  }
}

}  // namespace
}  // namespace cogil

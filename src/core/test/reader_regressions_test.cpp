// Inputs the fuzzers (fuzz/) and their review turned up, each once mishandled by a reader of
// core: now an InputError naming the field, as every bad input.
#include <gtest/gtest.h>

#include "core/error.h"
#include "core/files.h"

namespace cogil {
namespace {

std::string input_error(const Json& demonstration) {
  try {
    parse_demonstration(demonstration, "demo.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

Json demo_with_grip(const Json& grip) {
  Json d = Json::parse(R"({"behavior": "reaching", "teacher": "t1", "arm": "right",
    "samples": [{"t": 0, "hand": [30, -25, -20]}, {"t": 0.5, "hand": [40, -40, -30]}],
    "target": {"name": "box", "start": [40, -40, -46], "size": [18, 18, 12]}})");
  d["samples"][1]["grip"] = grip;
  return d;
}

// An integer beyond int's range was narrowed: 2^32 + 1 read as grip 1 (closed), accepted.
TEST(ReaderRegressions, AnIntegerOutOfRangeIsNotNarrowed) {
  for (const Json& grip : {Json(4294967297LL), Json(4294967296ULL), Json(-4294967295LL),
                           Json(18446744073709551615ULL), Json(2147483648LL)}) {
    const std::string e = input_error(demo_with_grip(grip));
    EXPECT_NE(e.find("samples[1].grip"), std::string::npos) << grip << ": " << e;
    EXPECT_NE(e.find("in range"), std::string::npos) << grip << ": " << e;
  }
  EXPECT_EQ(input_error(demo_with_grip(1)), "");
  EXPECT_NE(input_error(demo_with_grip(2)).find("is not 0 (open) or 1 (closed)"),
            std::string::npos);
}

}  // namespace
}  // namespace cogil

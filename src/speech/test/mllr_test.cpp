// MLLR transforms as values (mllr.h): PocketSphinx's text read back, composition, and the
// calibration voices' shift as every recogniser applies it by default.
#include <gtest/gtest.h>

#include <random>

#include "speech/mllr.h"

namespace cogil {
namespace {

MllrTransform random_transform(std::mt19937& rng, int streams, int n) {
  std::uniform_real_distribution<double> u(-1, 1);
  MllrTransform t;
  for (int s = 0; s < streams; ++s) {
    MllrStream m{Eigen::MatrixXd::Identity(n, n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
    for (int r = 0; r < n; ++r) {
      for (int c = 0; c < n; ++c) m.a(r, c) += 0.3 * u(rng);
      m.b[r] = 5 * u(rng);
      m.variance[r] = 1 + 0.5 * u(rng);
    }
    t.streams.push_back(m);
  }
  return t;
}

Eigen::VectorXd apply(const MllrStream& s, const Eigen::VectorXd& mean) {
  return s.a * mean + s.b;
}

TEST(Mllr, TextReadsBackToTheSameTransform) {
  std::mt19937 rng(3);
  const MllrTransform t = random_transform(rng, 3, 13);
  const MllrTransform back = parse_mllr(to_text(t));
  ASSERT_EQ(back.streams.size(), 3u);
  for (int s = 0; s < 3; ++s) {
    EXPECT_LT((back.streams[s].a - t.streams[s].a).cwiseAbs().maxCoeff(), 1e-8);
    EXPECT_LT((back.streams[s].b - t.streams[s].b).cwiseAbs().maxCoeff(), 1e-8);
    EXPECT_LT((back.streams[s].variance - t.streams[s].variance).cwiseAbs().maxCoeff(), 1e-8);
  }
}

// Moving a mean by the composition is moving it by the inner transform and then the outer.
TEST(Mllr, TheCompositionMovesAMeanAsBothInTurn) {
  std::mt19937 rng(5);
  std::normal_distribution<double> g(0, 10);
  for (int trial = 0; trial < 20; ++trial) {
    const MllrTransform outer = random_transform(rng, 2, 7), inner = random_transform(rng, 2, 7);
    const MllrTransform both = compose(outer, inner);
    for (int s = 0; s < 2; ++s) {
      Eigen::VectorXd mean(7);
      for (int i = 0; i < 7; ++i) mean[i] = g(rng);
      const Eigen::VectorXd once = apply(both.streams[s], mean);
      const Eigen::VectorXd twice = apply(outer.streams[s], apply(inner.streams[s], mean));
      EXPECT_LT((once - twice).norm(), 1e-9 * (1 + twice.norm()));
    }
  }
  EXPECT_THROW(compose(random_transform(rng, 2, 7), random_transform(rng, 3, 7)),
               std::runtime_error);
  EXPECT_THROW(compose(random_transform(rng, 2, 7), random_transform(rng, 2, 6)),
               std::runtime_error);
}

TEST(Mllr, TheCalibrationVoicesShiftKeepsTheMatrixAndMovesTheMeans) {
  const MllrTransform& shift = calibration_voices_shift();
  ASSERT_EQ(shift.streams.size(), 3u);  // the en-us model's streams: cepstra, deltas, double deltas
  for (const MllrStream& s : shift.streams) {
    EXPECT_TRUE(s.a.isIdentity(0));
    EXPECT_GT(s.b.norm(), 0.1);
  }
  const MllrTransform back = parse_mllr(calibration_voices_mllr());
  ASSERT_EQ(back.streams.size(), 3u);
  for (int s = 0; s < 3; ++s) {
    EXPECT_TRUE(back.streams[s].a.isIdentity(0));
    EXPECT_LT((back.streams[s].b - shift.streams[s].b).norm(), 1e-8) << s;
  }
}

TEST(Mllr, MalformedTextIsAnErrorNamingWhatIsMissing) {
  for (const char* text : {"", "2\n3\n", "1\n3\n13\n1 2 3", "1\n0\n", "1\nx\n", "1\n1.5\n1\n1 0 1",
                           "1\n1\n1\n1 0 1 9", "1\n1\n1\n1 nan 1"}) {
    EXPECT_THROW(parse_mllr(text), std::runtime_error) << text;
  }
  try {
    parse_mllr("1\n1\n2\n1 0 0 1\n0.5");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("shift"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cogil

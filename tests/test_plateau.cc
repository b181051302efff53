// The convergence stop rule (env/plateau.h): still improving by more than 2 % over the last
// quarter -> go on; not -> plateaued; too few scores, or NaNs (updates not scored) -> go on.
#include <gtest/gtest.h>

#include <cmath>

#include "env/plateau.h"

namespace davil {
namespace {

TEST(Plateau, StopsOnlyWhenTheLastQuarterDidNotImproveByTheFraction) {
  PlateauRule r{0.02, 8};
  // Falling 5 % a validation: the last quarter is well below the best before it.
  std::vector<double> falling;
  for (int i = 0; i < 12; ++i) falling.push_back(0.02 * std::pow(0.95, i));
  EXPECT_FALSE(plateaued(falling, r));
  // Flat after the 6th: the last quarter (3 of 12) is no better than before.
  std::vector<double> flat = falling;
  for (int i = 6; i < 12; ++i) flat[size_t(i)] = flat[5] * (1 + 0.001 * (i % 2));
  EXPECT_TRUE(plateaued(flat, r));
  // An improvement of 1.9 % in the last quarter is a plateau at 2 %, of 2.1 % is not.
  std::vector<double> v(12, 0.01);
  v[11] = 0.01 * (1 - 0.019);
  EXPECT_TRUE(plateaued(v, r));
  v[11] = 0.01 * (1 - 0.021);
  EXPECT_FALSE(plateaued(v, r));
}

TEST(Plateau, TooFewScoresOrUnscoredUpdatesNeverStop) {
  PlateauRule r{0.02, 8};
  EXPECT_FALSE(plateaued(std::vector<double>(7, 0.01), r));
  std::vector<double> v(20, NAN);
  for (int i = 0; i < 7; ++i) v[size_t(3 * i)] = 0.01;
  EXPECT_FALSE(plateaued(v, r));  // 7 real scores among NaNs
  v[19] = 0.01;
  EXPECT_TRUE(plateaued(v, r));
}

TEST(Plateau, AWindowComparesMeansSoOneLuckyScoreDoesNotStopARun) {
  PlateauRule r{0.02, 8, 4};
  // Noisy but improving 1 % a validation: single scores would call a plateau (the last quarter's
  // best is no better than an early lucky one), the means of 4 do not.
  std::vector<double> v;
  for (int i = 0; i < 16; ++i) v.push_back(0.01 * std::pow(0.99, i) * (i % 2 ? 1.03 : 0.97));
  v[1] = 0.0085;  // one lucky early score
  EXPECT_TRUE(plateaued(v, PlateauRule{0.02, 8, 0}));
  EXPECT_FALSE(plateaued(v, r));
  // Flat in the mean: the last 4 against the best 4 in a row before them.
  std::vector<double> flat(16, 0.01);
  for (int i = 0; i < 16; ++i) flat[size_t(i)] *= i % 2 ? 1.03 : 0.97;
  EXPECT_TRUE(plateaued(flat, r));
  // The window's mean 1.9 % lower is a plateau at 2 %, 2.1 % lower is not.
  std::vector<double> w(12, 0.01);
  for (int i = 8; i < 12; ++i) w[size_t(i)] = 0.01 * (1 - 0.019);
  EXPECT_TRUE(plateaued(w, r));
  for (int i = 8; i < 12; ++i) w[size_t(i)] = 0.01 * (1 - 0.021);
  EXPECT_FALSE(plateaued(w, r));
  // Fewer than two windows of scores: go on.
  EXPECT_FALSE(plateaued(std::vector<double>(7, 0.01), PlateauRule{0.02, 2, 4}));
  EXPECT_TRUE(plateaued(std::vector<double>(8, 0.01), PlateauRule{0.02, 2, 4}));
}

TEST(Plateau, TheExportedNetworkIsTheNewestWithinTheFractionOfTheBest) {
  // The v4 real crate's validations: a dropped goal late in the run makes the last the worst.
  const std::vector<double> crate = {0.0129, 0.0264, 0.00102, 0.00107, 0.0166, 0.0138, 0.000911, 0.000882,
                                     0.0169, 0.000916, 0.00297, 0.00837, 0.00102, 0.00104, 0.176, 0.2215};
  EXPECT_EQ(exported_index(crate, 0.02), 7);  // 0.000882, the best; 0.000911 is 3.3 % worse
  EXPECT_EQ(exported_index(crate, 0.04), 9);  // 0.000916 is within 4 % and newer
  // Among equals (within 2 %) the newest; the best itself when nothing after it is close.
  EXPECT_EQ(exported_index({0.010, 0.0080, 0.0081, 0.0090}, 0.02), 2);
  EXPECT_EQ(exported_index({0.010, 0.0080, 0.0090}, 0.02), 1);
  EXPECT_EQ(exported_index({0.010, NAN, 0.0101, NAN}, 0.02), 2);  // unscored updates skipped
  EXPECT_EQ(exported_index({NAN, NAN}, 0.02), -1);
  EXPECT_EQ(exported_index({}, 0.02), -1);
}

}  // namespace
}  // namespace davil

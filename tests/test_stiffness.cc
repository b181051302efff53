// Stiffness sources: the OIC baseline's per-episode draw and the K parser.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "controller/stiffness_source.h"

namespace davil {
namespace {

TEST(Stiffness, UniformDrawIsOnTheBinsInRangeDeterministicAndVaries) {
  UniformStiffness u = oic_stiffness();
  std::set<double> seen;
  for (uint64_t seed = 0; seed < 200; ++seed) {
    u.reset(seed);
    StiffnessPair k = u.at(0);
    EXPECT_EQ(k[0], k[1]);  // both arms alike, as the paper's policy
    EXPECT_TRUE(StiffnessBins::policy().contains(k[0]));
    for (int i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(std::fmod(k[0][i], 20.0), 0.0);  // multiples of 20
    seen.insert(k[0][0]);
    EXPECT_EQ(u.at(5000)[0], k[0]);  // fixed for the whole episode
    u.reset(seed);
    EXPECT_EQ(u.at(0)[0], k[0]);     // same seed, same draw
  }
  EXPECT_EQ(seen.size(), size_t(StiffnessBins::policy().count(0)));  // every bin drawn in 200 episodes
}

TEST(Stiffness, PolicyBinsSpanTheLandscapesRangeInMultiplesOf20) {
  const StiffnessBins& b = StiffnessBins::policy();
  for (int a = 0; a < 6; ++a) {
    ASSERT_GE(b.count(a), 10);
    for (int i = 0; i < b.count(a); ++i) {
      EXPECT_DOUBLE_EQ(std::fmod(b.values[a][i], 20.0), 0.0) << a << " " << i;
      if (i > 0) {
        double ratio = b.values[a][i] / b.values[a][i - 1];
        EXPECT_GT(ratio, 1.3) << a << " " << i;  // about sqrt(2) apart
        EXPECT_LT(ratio, 2.01) << a << " " << i;
      }
    }
  }
  EXPECT_EQ(b.values[0].front(), 100);
  EXPECT_EQ(b.values[0].back(), 25600);
  EXPECT_EQ(b.values[3].front(), 20);
  EXPECT_EQ(b.values[3].back(), 2560);
  EXPECT_THROW(b.at({0, 0, 0, 0, 0, 99}), std::out_of_range);
}

TEST(Stiffness, ParserNamesBadText) {
  EXPECT_EQ(parse_stiffness("1,2,3,4,5,6")[5], 6.0);
  EXPECT_THROW(parse_stiffness("1,2,3"), std::invalid_argument);
  EXPECT_THROW(parse_stiffness("1,2,3,4,5,nan"), std::invalid_argument);
  EXPECT_THROW(parse_stiffness("1,2,3,4,5,-6"), std::invalid_argument);
  EXPECT_THROW(parse_stiffness("1,2,3,4,5,6,7"), std::invalid_argument);
  EXPECT_THROW(parse_stiffness("1e9,2,3,4,5,6"), std::invalid_argument);  // above kMaxStiffness
  EXPECT_EQ(parse_stiffness("100000,0,0,0,0,0")[0], kMaxStiffness);
}

}  // namespace
}  // namespace davil

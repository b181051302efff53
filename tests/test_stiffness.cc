// Stiffness sources: the OIC baseline's per-episode draw and the K parser.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "policy/stiffness_source.h"

namespace davil {
namespace {

TEST(Stiffness, UniformDrawIsOnTheBinsInRangeDeterministicAndVaries) {
  UniformStiffness u = oic_stiffness();
  std::set<double> seen;
  for (uint64_t seed = 0; seed < 200; ++seed) {
    u.reset(seed);
    StiffnessPair k = u.at(0);
    EXPECT_EQ(k[0], k[1]);  // both arms alike, as the paper's policy
    EXPECT_TRUE(StiffnessBins::oic().contains(k[0]));
    for (int i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(std::fmod(k[0][i], 20.0), 0.0);  // multiples of 20
    seen.insert(k[0][0]);
    EXPECT_EQ(u.at(5000)[0], k[0]);  // fixed for the whole episode
    u.reset(seed);
    EXPECT_EQ(u.at(0)[0], k[0]);     // same seed, same draw
  }
  EXPECT_EQ(seen.size(), size_t(StiffnessBins::oic().count(0)));  // every bin drawn in 200 episodes
  EXPECT_EQ(*seen.rbegin(), 25600);  // OIC keeps the first set's range
}

TEST(Stiffness, PolicyBinsSpanTheLandscapesRangeInMultiplesOf20) {
  for (const StiffnessBins* set : {&StiffnessBins::first(), &StiffnessBins::policy()}) {
    const StiffnessBins& b = *set;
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
      // The prior (and the first decision's previous K) stands on 1600 N/m / 320 Nm/rad in both.
      EXPECT_EQ(b.values[a][size_t(StiffnessBins::prior_index(b.values[a], a))], a < 3 ? 1600 : 320);
    }
    EXPECT_EQ(b.values[0].front(), 100);
    EXPECT_EQ(b.values[3].front(), 20);
    EXPECT_THROW(b.at({0, 0, 0, 0, 0, 99}), std::out_of_range);
    EXPECT_TRUE(StiffnessBins::known(b.values));
  }
  // The first set: the 28 committed policies; the policy set: one step past every real edge
  // (<= 25600) and to kMaxStiffness, the ideal optimum of three objects.
  EXPECT_EQ(StiffnessBins::first().values[0].back(), 25600);
  EXPECT_EQ(StiffnessBins::first().values[3].back(), 2560);
  EXPECT_EQ(StiffnessBins::policy().values[0].back(), kMaxStiffness);
  EXPECT_EQ(StiffnessBins::policy().values[0][17], 36200);
  EXPECT_EQ(StiffnessBins::policy().values[3].back(), 10000);
  // The first set's prior bin is its middle one: the committed policies start where they did.
  EXPECT_EQ(StiffnessBins::prior_index(StiffnessBins::first().values[0], 0), StiffnessBins::first().count(0) / 2);
  EXPECT_EQ(StiffnessBins::prior_index(StiffnessBins::first().values[3], 3), StiffnessBins::first().count(3) / 2);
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

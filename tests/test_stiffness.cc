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
    for (int i = 0; i < 6; ++i) {
      EXPECT_GE(k[0][i], 20.0);
      EXPECT_LE(k[0][i], 2 * default_stiffness()[i]);
      EXPECT_DOUBLE_EQ(std::fmod(k[0][i], 20.0), 0.0);
    }
    seen.insert(k[0][0]);
    EXPECT_EQ(u.at(5000)[0], k[0]);  // fixed for the whole episode
    u.reset(seed);
    EXPECT_EQ(u.at(0)[0], k[0]);     // same seed, same draw
  }
  EXPECT_GT(seen.size(), 50u);
}

TEST(Stiffness, ParserNamesBadText) {
  EXPECT_EQ(parse_stiffness("1,2,3,4,5,6")[5], 6.0);
  EXPECT_THROW(parse_stiffness("1,2,3"), std::invalid_argument);
  EXPECT_THROW(parse_stiffness("1,2,3,4,5,nan"), std::invalid_argument);
  EXPECT_THROW(parse_stiffness("1,2,3,4,5,-6"), std::invalid_argument);
  EXPECT_THROW(parse_stiffness("1,2,3,4,5,6,7"), std::invalid_argument);
}

}  // namespace
}  // namespace davil

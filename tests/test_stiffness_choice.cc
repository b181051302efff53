// StiffnessChoice / StiffnessSources: the one place an in-process tool picks its stiffness
// source. Each choice gives its kind of source with the asked K; a policy's source is kept
// while the policy is the same (its K trace readable after the episode) and replaced for
// another; a bad --k-source is named.
#include <gtest/gtest.h>

#include "env/stiffness_choice.h"

namespace davil {
namespace {

Policy chair() { return Policy::load(std::string(DAVIL_SOURCE_DIR) + "/policies/ideal/ours_chair.bin"); }

TEST(StiffnessChoice, EachChoiceGivesItsSource) {
  StiffnessSources s;
  const Vector6d k = (Vector6d() << 1, 2, 3, 4, 5, 6).finished();
  StiffnessSource& fixed = s.get(StiffnessChoice::fixed(k));
  EXPECT_NE(dynamic_cast<FixedStiffness*>(&fixed), nullptr);
  EXPECT_EQ(fixed.at(0)[1], k);
  EXPECT_EQ(s.get(StiffnessChoice::fixed(2 * k)).at(0)[0], 2 * k);  // a new K, not the last one
  StiffnessSource& oic = s.get(StiffnessChoice::uniform());
  EXPECT_NE(dynamic_cast<UniformStiffness*>(&oic), nullptr);
  oic.reset(7);
  const StiffnessPair a = oic.at(0);
  UniformStiffness alone = oic_stiffness();
  alone.reset(7);
  EXPECT_EQ(a, alone.at(0));  // the OIC draw of that seed
  EXPECT_EQ(s.learned(), nullptr);
}

TEST(StiffnessChoice, APolicySourceIsKeptForItsPolicyAndReplacedForAnother) {
  const Policy p = chair(), q = chair();
  StiffnessSources s;
  StiffnessSource& first = s.get(StiffnessChoice::learned(p));
  EXPECT_NE(dynamic_cast<PolicyStiffness*>(&first), nullptr);
  EXPECT_EQ(&s.get(StiffnessChoice::learned(p)), &first);
  EXPECT_EQ(s.learned(), &first);
  first.reset(1);
  EXPECT_EQ(first.at(0)[0], p.initial_k());  // before its first decision: the prior's K
  EXPECT_EQ(s.learned(), &s.get(StiffnessChoice::learned(q)));
  StiffnessChoice none = StiffnessChoice::learned(p);
  none.policy = nullptr;
  EXPECT_THROW(s.get(none), std::invalid_argument);
}

TEST(StiffnessChoice, TheKSourceFlagIsFixedOrUniform) {
  EXPECT_EQ(StiffnessChoice::parse_kind("fixed"), StiffnessChoice::Kind::kFixed);
  EXPECT_EQ(StiffnessChoice::parse_kind("uniform"), StiffnessChoice::Kind::kUniform);
  try {
    StiffnessChoice::parse_kind("oic");
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'oic'"), std::string::npos);
  }
  EXPECT_THROW(StiffnessChoice::parse_kind("policy"), std::invalid_argument);  // a policy comes by its file
}

// The policy_server's --source and the protocol name the same three sources.
TEST(StiffnessChoice, TheSourcesAreFixedUniformAndPolicy) {
  EXPECT_EQ(parse_stiffness_source("fixed"), StiffnessSourceKind::kFixed);
  EXPECT_EQ(parse_stiffness_source("uniform"), StiffnessSourceKind::kUniform);
  EXPECT_EQ(parse_stiffness_source("policy"), StiffnessSourceKind::kPolicy);
  try {
    parse_stiffness_source("Fixed");
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'Fixed': valid sources are fixed, uniform, policy"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace davil

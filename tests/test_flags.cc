// Command-line flags: every malformed command line is refused with exit code 2 and nothing is
// half-parsed into a run.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "node/flags.h"

namespace davil {
namespace {

struct Parsed {
  bool ok;
  int code;
};

Parsed parse(Flags& f, std::vector<std::string> args) {
  args.insert(args.begin(), "prog");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  int code = -1;
  bool ok = f.parse(int(argv.size()), argv.data(), &code);
  return {ok, code};
}

Flags make() {
  Flags f("prog", "test");
  f.add("jobs", "2", "threads");
  f.add("mass", "1", "kg");
  f.add_bool("resume", "resume");
  return f;
}

TEST(Flags, ValuesDefaultsAndBothSpellings) {
  Flags f = make();
  ASSERT_TRUE(parse(f, {"--jobs", "4", "--mass=2.5"}).ok);
  EXPECT_EQ(f.integer("jobs"), 4);
  EXPECT_DOUBLE_EQ(f.num("mass"), 2.5);
  EXPECT_FALSE(f.on("resume"));
  Flags g = make();
  ASSERT_TRUE(parse(g, {"--resume"}).ok);
  EXPECT_TRUE(g.on("resume"));
  EXPECT_EQ(g.integer("jobs"), 2);
  Flags h = make();
  ASSERT_TRUE(parse(h, {"--resume=no"}).ok);
  EXPECT_FALSE(h.on("resume"));
}

TEST(Flags, MalformedCommandLinesExitTwo) {
  for (std::vector<std::string> bad : std::vector<std::vector<std::string>>{
           {"--unknown", "1"}, {"stray"}, {"--jobs"}, {"--resume=maybe"}}) {
    Flags f = make();
    Parsed p = parse(f, bad);
    EXPECT_FALSE(p.ok) << bad[0];
    EXPECT_EQ(p.code, 2) << bad[0];
  }
  Flags f = make();
  Parsed p = parse(f, {"--help"});
  EXPECT_FALSE(p.ok);
  EXPECT_EQ(p.code, 0);
}

TEST(Flags, NumbersAreCheckedWhereRead) {
  Flags f = make();
  ASSERT_TRUE(parse(f, {"--jobs", "3x", "--mass", "nan"}).ok);
  EXPECT_THROW(f.integer("jobs"), std::invalid_argument);
  EXPECT_THROW(f.num("mass"), std::invalid_argument);
  Flags g = make();
  ASSERT_TRUE(parse(g, {"--jobs", "0"}).ok);
  EXPECT_EQ(g.integer("jobs"), 0);
  try {
    g.integer("jobs", 1, 256);
    FAIL() << "0 threads accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--jobs"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("1..256"), std::string::npos) << e.what();
  }
  Flags h = make();
  ASSERT_TRUE(parse(h, {"--jobs", "256", "--mass", "-1"}).ok);
  EXPECT_EQ(h.integer("jobs", 1, 256), 256);
  EXPECT_DOUBLE_EQ(h.num("mass", -1, 5), -1.0);  // the bounds are inclusive
  try {
    h.num("mass", 0, 5);
    FAIL() << "a negative value accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--mass: -1 is outside 0..5"), std::string::npos) << e.what();
  }
}

// --stiffness-tank, --load-feedforward: a switch is on or off, and any other word names the flag.
TEST(Flags, OnOffSwitchesTakeNothingElse) {
  Flags f("prog", "test");
  f.add("tank", "on", "switch");
  f.add("load", "on", "switch");
  ASSERT_TRUE(parse(f, {"--load", "off"}).ok);
  EXPECT_TRUE(f.on_off("tank"));
  EXPECT_FALSE(f.on_off("load"));
  Flags g("prog", "test");
  g.add("tank", "on", "switch");
  ASSERT_TRUE(parse(g, {"--tank", "maybe"}).ok);
  try {
    g.on_off("tank");
    FAIL() << "no error for 'maybe'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--tank 'maybe'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace davil

// The evaluation protocol (env/evaluation.h): its size and order, every method on the same
// goals, shards that partition it, the merge's checks, and a fingerprint that changes with
// anything the results depend on (here: one policy file's bytes).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "env/carry_over.h"
#include "env/evaluation.h"
#include "env/evaluation_runner.h"

namespace davil {
namespace {

namespace fs = std::filesystem;

ProtocolOptions full() {
  ProtocolOptions o;
  o.root = DAVIL_SOURCE_DIR;
  return o;
}

// A scratch repository root with copies of what a protocol reads (policies/, the landscape).
fs::path copy_of_root(const std::string& name) {
  const fs::path root = fs::temp_directory_path() / name;
  fs::remove_all(root);
  fs::create_directories(root / "results");
  fs::create_directories(root / "policies");
  for (const char* cond : {"ideal", "real"})  // the protocol's policies, not the retraining's
    fs::copy(fs::path(DAVIL_SOURCE_DIR) / "policies" / cond, root / "policies" / cond, fs::copy_options::recursive);
  fs::copy(fs::path(DAVIL_SOURCE_DIR) / "results" / "landscape", root / "results" / "landscape", fs::copy_options::recursive);
  return root;
}

TEST(Protocol, HoldsEveryMethodOnTheSameGoalsInGoalMajorOrder) {
  const Protocol p(full());
  // ideal: 6 objects x 4 masses x 100 goals x 7 methods + 6 x 100 x 3 all-objects; real: 6 x 4 x 25 x 4
  ASSERT_EQ(p.episodes().size(), size_t(6 * 4 * 100 * 7 + 6 * 100 * 3 + 6 * 4 * 25 * 4));
  std::map<std::string, std::set<int64_t>> seeds;  // method|condition -> goal seeds
  int64_t last_seed = 0;
  for (size_t i = 0; i < p.episodes().size(); ++i) {
    const EvalEpisode& e = p.episodes()[i];
    EXPECT_EQ(e.index, i);
    EXPECT_GE(e.seed, last_seed);  // goal-major
    last_seed = e.seed;
    seeds[e.method + "|" + e.condition + "|" + e.object].insert(e.seed);
    if (e.method.size() > 4 && e.method.substr(e.method.size() - 4) == "-all") {
      EXPECT_EQ(e.mass, 1.0);
    }
    EXPECT_EQ(p.index_of([&] {
      EpisodeRow r;
      r.method = e.method, r.object = e.object, r.mass = e.mass, r.condition = e.condition, r.seed = e.seed;
      return r;
    }()), long(i));
  }
  for (const auto& [k, s] : seeds) {
    const bool real = k.find("|real|") != std::string::npos;
    EXPECT_EQ(s.size(), real ? 25u : 100u) << k;
    EXPECT_EQ(*s.begin(), 20001) << k;
  }
  EXPECT_EQ(p.method(p.episodes()[0]).law, "qp");
}

TEST(Protocol, ShardsPartitionItAndTheMergeChecksDuplicates) {
  ProtocolOptions o = full();
  o.goals = 2, o.real_goals = 1;
  const Protocol p(o);
  std::vector<size_t> seen(p.episodes().size(), 0);
  for (int i = 0; i < 3; ++i)
    for (const auto& e : p.shard(i, 3)) ++seen[e.index];
  for (size_t n : seen) EXPECT_EQ(n, 1u);
  EXPECT_THROW(p.shard(3, 3), std::invalid_argument);
  EXPECT_EQ(parse_shard("2/3"), std::make_pair(1, 3));
  for (const char* bad : {"0/2", "3/2", "1/0", "a/b", "1/2x", ""}) EXPECT_THROW(parse_shard(bad), std::invalid_argument) << bad;

  auto row = [&](size_t i, double err) {
    const EvalEpisode& e = p.episodes()[i];
    EpisodeRow r;
    r.method = e.method, r.object = e.object, r.mass = e.mass, r.condition = e.condition, r.seed = e.seed;
    r.tracking_error = err;
    r.wall_s = double(i);
    return r;
  };
  size_t missing = 0;
  // Out of order and split over two inputs, with one duplicate differing only in wall_s.
  auto dup = row(5, 0.01);
  dup.wall_s = 99;
  const auto merged = merge_episode_rows(p, {{row(7, 0.02), row(5, 0.01)}, {dup, row(0, 0.03)}}, &missing);
  ASSERT_EQ(merged.size(), 3u);
  EXPECT_EQ(missing, p.episodes().size() - 3);
  EXPECT_EQ(p.index_of(merged[0]), 0);
  EXPECT_EQ(p.index_of(merged[1]), 5);
  EXPECT_EQ(p.index_of(merged[2]), 7);
  EXPECT_THROW(merge_episode_rows(p, {{row(5, 0.01)}, {row(5, 0.02)}}, &missing), std::runtime_error);
  EpisodeRow stranger = row(0, 0.01);
  stranger.seed = 5;  // not a goal of this protocol
  EXPECT_THROW(merge_episode_rows(p, {{stranger}}, &missing), std::runtime_error);
}

TEST(Protocol, TheFingerprintChangesWithAPolicyFileAndAMissingFileIsNamed) {
  const fs::path root = copy_of_root("davil_protocol_root");
  ProtocolOptions o = full();
  o.root = root.string();
  o.goals = 1, o.real_goals = 1;
  const std::string before = Protocol(o).fingerprint();
  EXPECT_EQ(Protocol(o).fingerprint(), before);
  { std::ofstream(root / "policies" / "ideal" / "ours_chair.bin", std::ios::app) << "x"; }
  EXPECT_NE(Protocol(o).fingerprint(), before);
  fs::remove(root / "policies" / "real" / "ours_stool.bin");
  try {
    Protocol q(o);
    ADD_FAILURE() << "a missing policy file was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("ours_stool.bin"), std::string::npos) << e.what();
  }
  ProtocolOptions bad = full();
  bad.objects = {"sofa"};
  EXPECT_THROW(Protocol{bad}, std::invalid_argument);
  bad = full();
  bad.masses = {3.0};
  EXPECT_THROW(Protocol{bad}, std::invalid_argument);
  fs::remove_all(root);
}

// --reuse: the rows of the methods whose inputs did not change carry over, the others do not;
// a carried row that no longer comes out the same is caught by running it again.
TEST(CarryOver, KeepsTheUnchangedMethodsAndRerunsTheChangedOnes) {
  const fs::path root = copy_of_root("davil_carry_root");
  ProtocolOptions o = full();
  o.root = root.string();
  o.goals = 2, o.real_goals = 1;
  o.objects = {"crate", "chair"};
  o.masses = {0.5};
  const Protocol before(o);
  std::vector<EpisodeRow> old_rows;
  for (const auto& e : before.episodes()) {
    EpisodeRow r;
    r.method = e.method, r.object = e.object, r.mass = e.mass, r.condition = e.condition, r.seed = e.seed;
    r.tracking_error = 0.001 * double(e.index + 1);
    old_rows.push_back(r);
  }
  EpisodeRow stranger = old_rows[0];
  stranger.seed = 7;  // not a goal of the new protocol: left out
  old_rows.push_back(stranger);
  // A retrained crate policy and a new best fixed K for the chair (ideal).
  { std::ofstream(root / "policies" / "ideal" / "ours_crate.bin", std::ios::app) << "x"; }
  {
    std::ifstream in(root / "results" / "landscape" / "best_fixed_k.csv");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()), out, line;
    std::istringstream ls(text);
    while (std::getline(ls, line)) out += (line.rfind("ideal,chair,", 0) == 0 ? "ideal,chair,1600,1600,1600,160,160,160,0.01,0,0" : line) + "\n";
    std::ofstream(root / "results" / "landscape" / "best_fixed_k.csv") << out;
  }
  const Protocol now(o);
  const CarryOver c = carry_over(now, before.fingerprint(), old_rows);
  size_t expect = 0;
  for (const auto& e : now.episodes()) {
    const bool changed = (e.condition == "ideal" && e.object == "crate" && e.method == "ours") ||
                         (e.condition == "ideal" && e.object == "chair" && e.method == "best-fixed");
    expect += !changed;
    EXPECT_EQ(c.rerun.count(now.method(e).fingerprint), size_t(changed)) << e.key();
  }
  ASSERT_EQ(c.rows.size(), expect);
  EXPECT_EQ(c.rows.size(), now.episodes().size() - 4);  // 2 goals x the two changed methods
  long last = -1;
  for (const auto& r : c.rows) {
    const long i = now.index_of(r);
    ASSERT_GT(i, last);  // protocol order
    last = i;
    EXPECT_EQ(r.tracking_error, 0.001 * double(i + 1));  // the old row itself
    EXPECT_FALSE(r.object == "crate" && r.method == "ours" && r.condition == "ideal");
  }
  // Nothing carries from a run of other inputs altogether.
  EXPECT_TRUE(carry_over(now, "protocol 1\n", old_rows).rows.empty());
  fs::remove_all(root);
}

TEST(CarryOver, ACarriedRowThatNoLongerComesOutTheSameIsCaught) {
  ProtocolOptions o = full();
  o.goals = 1, o.real_goals = 0;
  o.objects = {"crate"};
  o.masses = {0.5};
  const Protocol p(o);
  const EvaluationRunner runner(p);
  EvalEpisode ic;
  for (const auto& e : p.episodes())
    if (e.method == "ic") ic = e;
  ASSERT_EQ(ic.method, "ic");
  EpisodeRow row = runner.run(ic);
  row.wall_s += 5;  // wall time is not a result
  EXPECT_EQ(check_carried(p, runner, {row}, 4, 1), "");
  row.tracking_error += 1e-7;
  const std::string why = check_carried(p, runner, {row}, 4, 1);
  EXPECT_NE(why.find(row.key()), std::string::npos) << why;
}

}  // namespace
}  // namespace davil

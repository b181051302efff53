// ScoredStiffness (tools/reward_audit): a source scored with training's reward gets, for a
// policy, exactly the return training's RolloutRecorder gives the same episode; for a constant
// K, no EMA term, and the end terms of how the episode ended.
#include <gtest/gtest.h>

#include "env/episode_runner.h"
#include "env/policy_stiffness.h"
#include "env/rollout_recorder.h"
#include "env/scored_stiffness.h"
#include "env/workspace.h"
#include "policy/train_config.h"

namespace davil {
namespace {

Policy chair() { return Policy::load(std::string(DAVIL_SOURCE_DIR) + "/policies/ideal/ours_chair.bin"); }

EpisodeConfig episode(double mass, int64_t seed) {
  EpisodeConfig c;
  c.task = make_task("chair", mass, seed);
  c.stop_when_dropped = true;
  return c;
}

TEST(ScoredStiffness, APolicyScoresTheReturnTrainingGivesIt) {
  const Policy p = chair();
  const TrainConfig cfg = TrainConfig::parse(p.file().config_text, "chair policy");
  EpisodeRunner runner;
  PolicyStiffness trained(p, false);  // sampled, as in training
  RolloutRecorder recorder(cfg.reward, p.period_ticks(), nullptr, nullptr);
  trained.observe(&recorder);
  const EpisodeResult a = runner.run(episode(2.5, 3), trained);
  recorder.finish(a.metrics);

  PolicyStiffness again(p, false);
  ScoredStiffness scored(again, cfg.reward, p.clock());
  const EpisodeResult b = runner.run(episode(2.5, 3), scored);
  scored.finish(b.metrics);
  ASSERT_EQ(a.metrics.torque_digest(), b.metrics.torque_digest());  // the same episode
  EXPECT_EQ(scored.reward().total(), recorder.reward().total());
  EXPECT_EQ(scored.reward().object, recorder.reward().object);
  EXPECT_EQ(scored.reward().ema, recorder.reward().ema);
  EXPECT_GT(scored.reward().object, 50);  // ~195 decisions, each up to w_object
  EXPECT_GT(scored.reward().ema, 0);      // a sampled K leaves its EMA now and then
}

TEST(ScoredStiffness, AConstantKHasNoEmaTermAndTheEndItReached) {
  const Policy p = chair();
  const TrainConfig cfg = TrainConfig::parse(p.file().config_text, "chair policy");
  EpisodeRunner runner;
  FixedStiffness stiff((Vector6d() << 6400, 6400, 6400, 640, 640, 640).finished());
  ScoredStiffness scored(stiff, cfg.reward, p.clock());
  const EpisodeResult r = runner.run(episode(0.5, 2), scored);
  scored.finish(r.metrics);
  ASSERT_TRUE(r.metrics.success());
  EXPECT_EQ(scored.reward().ema, 0);
  EXPECT_EQ(scored.reward().goal, cfg.reward.w_goal);
  EXPECT_EQ(scored.reward().drop, 0);
  EXPECT_GT(scored.reward().progress, 0);
  // Run again: reset() starts a new score, not a sum over both.
  const double first = scored.reward().total();
  const EpisodeResult again = runner.run(episode(0.5, 2), scored);
  scored.finish(again.metrics);
  EXPECT_EQ(scored.reward().total(), first);
}

}  // namespace
}  // namespace davil

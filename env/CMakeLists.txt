# The DA-VIL environment in one process, no LCM: the world loop (the sim and controller cores
# wired directly), the workspace goals are drawn from, the episode CSV, and the learning side:
# the reward, the learned policy as a stiffness source, the PPO trainer and the evaluation.
# Training, evaluation, tests and tools build on it.
add_library(davil_env STATIC episode_runner.cc limit_probe.cc workspace.cc episode_csv.cc reward.cc
  policy_stiffness.cc rollout_recorder.cc scored_stiffness.cc stiffness_choice.cc plateau.cc trainer.cc evaluation.cc evaluation_runner.cc carry_over.cc tick_trace.cc)
target_compile_definitions(davil_env PRIVATE DAVIL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
find_package(Threads REQUIRED)
target_link_libraries(davil_env PUBLIC davil_controller davil_sim davil_policy davil_rl Threads::Threads)

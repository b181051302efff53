# Benchmarks: bench binaries that print figures and ratios measured in the same run.
add_executable(sim_step_bench sim_step_bench.cc)
target_link_libraries(sim_step_bench PRIVATE davil_sim)

add_executable(controller_bench controller_bench.cc)
target_link_libraries(controller_bench PRIVATE davil_env)

add_executable(learning_bench learning_bench.cc)
target_link_libraries(learning_bench PRIVATE davil_env)

# Optional: our Eigen network against libtorch on the policy's sizes (docs/learning.md), built
# only where libtorch-dev is installed; the project does not depend on it.
find_package(Torch QUIET)
if(Torch_FOUND)
  add_executable(torch_mlp_bench torch_mlp_bench.cc)
  target_link_libraries(torch_mlp_bench PRIVATE davil_rl ${TORCH_LIBRARIES})
endif()

add_executable(episode_time_bench episode_time_bench.cc)
target_link_libraries(episode_time_bench PRIVATE davil_env)

# The messaging floor of the 1 kHz loop (bench/latency_floor.sh).
add_executable(lcm_pingpong lcm_pingpong.cc)
target_link_libraries(lcm_pingpong PRIVATE davil_node)

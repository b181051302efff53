# Benchmarks: bench binaries that print figures and ratios measured in the same run.
add_executable(sim_step_bench sim_step_bench.cc)
target_link_libraries(sim_step_bench PRIVATE davil_sim)

add_executable(controller_bench controller_bench.cc)
target_link_libraries(controller_bench PRIVATE davil_env)

add_executable(hurried_limits hurried_limits.cc)
target_link_libraries(hurried_limits PRIVATE davil_env davil_runtime)
add_executable(run_episodes run_episodes.cc)
find_package(Threads REQUIRED)
target_link_libraries(run_episodes PRIVATE davil_env davil_runtime Threads::Threads)

# Frames of an episode (off-screen OpenGL through GLFW: view/).
add_executable(render_episode render_episode.cc)
target_link_libraries(render_episode PRIVATE davil_env davil_runtime davil_view)

add_executable(measure_workspace measure_workspace.cc)
target_link_libraries(measure_workspace PRIVATE davil_env davil_runtime)

add_executable(train train.cc)
target_link_libraries(train PRIVATE davil_env davil_runtime)

add_executable(bus_probe bus_probe.cc)
target_link_libraries(bus_probe PRIVATE davil_node)

add_executable(evaluate evaluate.cc)
target_compile_definitions(evaluate PRIVATE DAVIL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(evaluate PRIVATE davil_env davil_runtime)

# A live run's trace from its lcm-logger file; the log-driven controller check (log/).
add_executable(log2csv log2csv.cc)
target_link_libraries(log2csv PRIVATE davil_log_trace)
add_executable(log_info log_info.cc)
target_link_libraries(log_info PRIVATE davil_log_trace)
add_executable(replay_check replay_check.cc)
target_link_libraries(replay_check PRIVATE davil_log_trace)

# Hostile traffic for the fuzz test.
add_executable(bus_fuzz bus_fuzz.cc)
target_link_libraries(bus_fuzz PRIVATE davil_fuzz_traffic)

# The viewer on the bus (or a log): MuJoCo's renderer in a window, or frames and a video.
add_executable(viewer viewer.cc)
target_link_libraries(viewer PRIVATE davil_bus_view davil_log_trace)
add_executable(png_diff png_diff.cc)
target_link_libraries(png_diff PRIVATE davil_view)
add_executable(reward_audit reward_audit.cc)
target_link_libraries(reward_audit PRIVATE davil_env davil_runtime Threads::Threads)

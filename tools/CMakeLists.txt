add_executable(hurried_limits hurried_limits.cc)
target_link_libraries(hurried_limits PRIVATE davil_env davil_runtime)
add_executable(run_episodes run_episodes.cc)
find_package(Threads REQUIRED)
target_link_libraries(run_episodes PRIVATE davil_env davil_runtime Threads::Threads)

add_executable(episode episode.cc)
target_link_libraries(episode PRIVATE davil_episode davil_env davil_trajectory_node davil_controller_node davil_node)

# Frames of an episode (off-screen OpenGL through GLFW).
find_package(glfw3 REQUIRED)
find_package(OpenGL REQUIRED)
# PNG frames through libpng, and MuJoCo's renderer in a GLFW context: the renders and the viewer.
find_package(PNG REQUIRED)
add_library(davil_view STATIC scene_view.cc png_file.cc)
target_include_directories(davil_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(davil_view PUBLIC davil_mujoco Eigen3::Eigen glfw OpenGL::GL PNG::PNG)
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

# A live run's trace from its lcm-logger file; the log-driven controller check (tools/log/).
add_subdirectory(log)
add_executable(log2csv log2csv.cc)
target_link_libraries(log2csv PRIVATE davil_log_trace)
add_executable(log_info log_info.cc)
target_link_libraries(log_info PRIVATE davil_log_trace)
add_executable(replay_check replay_check.cc)
target_link_libraries(replay_check PRIVATE davil_log_trace)

# Hostile traffic for the fuzz test.
add_executable(bus_fuzz bus_fuzz.cc fuzz_traffic.cc packet_mutator.cc)
target_include_directories(bus_fuzz PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(bus_fuzz PRIVATE davil_node)

# The viewer on the bus (or a log): MuJoCo's renderer in a window, or frames and a video.
add_executable(viewer viewer.cc bus_view.cc)
target_link_libraries(viewer PRIVATE davil_view davil_log_trace davil_trajectory_node davil_controller_node davil_node)
add_executable(png_diff png_diff.cc)
target_link_libraries(png_diff PRIVATE davil_view)
add_executable(reward_audit reward_audit.cc)
target_link_libraries(reward_audit PRIVATE davil_env davil_runtime Threads::Threads)

add_executable(run_episodes run_episodes.cc)
target_link_libraries(run_episodes PRIVATE davil_episode davil_node)

add_executable(episode episode.cc)
target_link_libraries(episode PRIVATE davil_episode davil_trajectory_node davil_node)

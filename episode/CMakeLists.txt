# The episode client (build/episode/episode, episode/main.cc): what an outside observer of the bus
# needs to run one episode, starting with the rule that says it has ended (EpisodeEnd).
add_library(davil_episode STATIC episode_end.cc)
target_include_directories(davil_episode PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(davil_episode PUBLIC davil_trajectory davil_node)

add_executable(episode main.cc)
target_link_libraries(episode PRIVATE davil_episode davil_env davil_trajectory_node davil_controller_node davil_node)

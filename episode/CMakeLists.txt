# The episode client (build/tools/episode, its main in tools/): what an outside observer of the
# bus needs to run one episode, starting with the rule that says it has ended (EpisodeEnd).
add_library(davil_episode STATIC episode_end.cc)
target_include_directories(davil_episode PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(davil_episode PUBLIC davil_trajectory davil_node)

# Stiffness for each episode over LCM: a trained policy, a fixed K or the OIC draw.
add_library(davil_policy_node STATIC policy_node.cc)
target_include_directories(davil_policy_node PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(davil_policy_node PUBLIC davil_policy davil_trajectory_node davil_node)

add_executable(policy_server main.cc)
target_link_libraries(policy_server PRIVATE davil_policy_node)

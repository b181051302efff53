# Trajectory library: grasp pairs, the pick-and-place plan, and the plans a consumer holds
# (plan_book).
add_library(davil_trajectory STATIC grasp_table.cc quintic.cc motion.cc plan.cc plan_book.cc)
target_include_directories(davil_trajectory PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_definitions(davil_trajectory PRIVATE DAVIL_MODELS_DIR="${DAVIL_MODELS_DIR}")
target_link_libraries(davil_trajectory PUBLIC davil_robot davil_runtime Eigen3::Eigen)

# LCM side: message conversions and the trajectory process.
add_library(davil_trajectory_node STATIC plan_msg.cc trajectory_node.cc)
target_link_libraries(davil_trajectory_node PUBLIC davil_trajectory davil_node)

add_executable(trajectory main.cc)
target_link_libraries(trajectory PRIVATE davil_trajectory_node)

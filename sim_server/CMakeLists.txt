# Physics library (no LCM) and the sim_server process.
add_library(davil_sim STATIC scene.cc command_guard.cc arm_condition.cc sim_core.cc)
target_include_directories(davil_sim PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_definitions(davil_sim PRIVATE DAVIL_MODELS_DIR="${DAVIL_MODELS_DIR}")
target_link_libraries(davil_sim PUBLIC davil_mujoco Eigen3::Eigen)

add_library(davil_sim_node STATIC sim_node.cc)
target_link_libraries(davil_sim_node PUBLIC davil_sim davil_node)

add_executable(sim_server main.cc)
target_link_libraries(sim_server PRIVATE davil_sim_node)

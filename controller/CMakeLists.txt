# Controller-side robot model (KDL from the URDF) and the controller process.
add_library(davil_controller STATIC controller_core.cc robot_model.cc dual_arm_model.cc qp_solver.cc dual_active_set_solver.cc slsqp_solver.cc impedance_task.cc cooperative_task.cc stiffness_tank.cc grasp_posture.cc carry_posture.cc qp_controller.cc braking_bound.cc ic_controller.cc osc_ic_controller.cc episode_metrics.cc task_controller.cc)
target_include_directories(davil_controller PUBLIC ${CMAKE_SOURCE_DIR} ${orocos_kdl_INCLUDE_DIRS} ${urdfdom_INCLUDE_DIRS})
target_compile_definitions(davil_controller PRIVATE DAVIL_MODELS_DIR="${DAVIL_MODELS_DIR}")
target_link_libraries(davil_controller PUBLIC davil_robot davil_trajectory davil_runtime Eigen3::Eigen ${orocos_kdl_LIBRARIES} ${urdfdom_LIBRARIES} NLopt::nlopt)

add_library(davil_controller_node STATIC controller_node.cc status_msg.cc)
target_link_libraries(davil_controller_node PUBLIC davil_controller davil_trajectory_node davil_node)

add_executable(controller main.cc)
target_link_libraries(controller PRIVATE davil_controller_node)

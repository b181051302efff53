include(GoogleTest)

# Unit and in-process tests.
foreach(t test_robot_model test_model_agreement test_gravity_hold test_objects)
  add_executable(${t} ${t}.cc)
  target_link_libraries(${t} PRIVATE davil_controller davil_sim davil_trajectory GTest::gtest_main)
  gtest_discover_tests(${t} PROPERTIES TIMEOUT 300)
endforeach()

add_executable(test_command_guard test_command_guard.cc)
target_link_libraries(test_command_guard PRIVATE davil_sim GTest::gtest_main)
gtest_discover_tests(test_command_guard PROPERTIES TIMEOUT 60)

# Multi-process tests: each starts the real process binaries on its own LCM port (ttl=0).
add_executable(test_sim_server_lcm test_sim_server_lcm.cc)
target_link_libraries(test_sim_server_lcm PRIVATE davil_controller davil_node GTest::gtest_main)
target_compile_definitions(test_sim_server_lcm PRIVATE SIM_SERVER_BIN="$<TARGET_FILE:sim_server>")
add_dependencies(test_sim_server_lcm sim_server)
gtest_discover_tests(test_sim_server_lcm PROPERTIES TIMEOUT 120)

include(GoogleTest)

# Unit and in-process tests.
foreach(t test_robot_model test_model_agreement test_gravity_hold test_objects)
  add_executable(${t} ${t}.cc)
  target_link_libraries(${t} PRIVATE davil_controller davil_sim davil_trajectory GTest::gtest_main)
  gtest_discover_tests(${t} PROPERTIES TIMEOUT 300)
endforeach()

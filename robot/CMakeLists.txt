# The vocabulary every module shares, written once: the vector types, the pose, the arm state,
# the stiffness with its range check and the policy's bins, the DoF count and every limit.
# Needs Eigen only.
add_library(davil_robot STATIC stiffness.cc stiffness_bins.cc)
target_include_directories(davil_robot PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(davil_robot PUBLIC Eigen3::Eigen)

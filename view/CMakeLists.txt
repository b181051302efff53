# Pictures of the scene: MuJoCo's renderer off-screen or in a GLFW window (scene_view), PNG frames
# through libpng (png_file), and the bus's messages as a scene to draw (bus_view). render_episode,
# viewer and png_diff (tools/) build on them.
find_package(glfw3 REQUIRED)
find_package(OpenGL REQUIRED)
find_package(PNG REQUIRED)
add_library(davil_view STATIC scene_view.cc png_file.cc)
target_include_directories(davil_view PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(davil_view PUBLIC davil_mujoco Eigen3::Eigen glfw OpenGL::GL PNG::PNG)
add_library(davil_bus_view STATIC bus_view.cc)
target_link_libraries(davil_bus_view PUBLIC davil_view davil_trajectory_node davil_controller_node davil_node)

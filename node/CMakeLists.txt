# The process runtime (node/). davil_runtime needs no LCM: flags, the real-time loop clock and
# scheduling, statistics, the process wrapper, run ids and the judgement of a state stream
# (state_stream) - the in-process tools link only it.
# davil_node adds what talks to the bus: decoding checked against the bytes (safe_decode) and
# the subscriptions, the confirmation of task requests, ARM_STATE as an ArmStateView.
add_library(davil_runtime STATIC rt_clock.cc stats.cc histogram.cc flags.cc process.cc realtime.cc run_id.cc state_stream.cc)
target_include_directories(davil_runtime PUBLIC ${CMAKE_SOURCE_DIR})

add_library(davil_node STATIC safe_decode.cc bus.cc task_confirmation.cc arm_state_msg.cc)
target_include_directories(davil_node PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(davil_node PUBLIC davil_runtime davil_lcmtypes Eigen3::Eigen)

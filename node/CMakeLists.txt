# The process runtime (node/). davil_runtime needs no LCM: flags, the real-time loop clock and
# scheduling, statistics, the process wrapper and run ids - the in-process tools link only it.
# davil_node adds what talks to the bus: decoding checked against the bytes (safe_decode) and
# the subscriptions, the confirmation of task requests.
add_library(davil_runtime STATIC rt_clock.cc stats.cc histogram.cc flags.cc process.cc realtime.cc run_id.cc)
target_include_directories(davil_runtime PUBLIC ${CMAKE_SOURCE_DIR})

add_library(davil_node STATIC safe_decode.cc bus.cc task_confirmation.cc)
target_include_directories(davil_node PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(davil_node PUBLIC davil_runtime davil_lcmtypes)

# Reading lcm-logger files: the event stream (log_file), a run's per-tick trace (log_trace), the
# log-driven controller check (log_replay) and a log's summary (log_summary). The tools log2csv,
# log_info, replay_check and viewer (tools/), and the tests, build on it.
add_library(davil_log_trace STATIC log_file.cc log_trace.cc log_replay.cc log_summary.cc)
target_include_directories(davil_log_trace PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(davil_log_trace PUBLIC davil_env davil_controller_node davil_node)

# The DA-VIL environment in one process, no LCM: the world loop (Scene + CommandGuard + plan +
# controller), the workspace goals are drawn from, the real-arm condition's driver side and the
# episode CSV. Training, evaluation, tests and tools build on it.
add_library(davil_env STATIC episode_runner.cc workspace.cc episode_csv.cc)
target_link_libraries(davil_env PUBLIC davil_controller davil_sim)

# The learned stiffness policy, for inference: the weights file, the training config it carries,
# the observation and the policy with its per-episode state (PolicyCore). Needs the controller's
# types (state, plan, stiffness bins) and the networks (rl/), but neither MuJoCo nor the trainer,
# so the policy_server links no simulator.
add_library(davil_policy STATIC policy_file.cc train_config.cc observation.cc policy.cc policy_core.cc)
target_include_directories(davil_policy PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_definitions(davil_policy PRIVATE DAVIL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(davil_policy PUBLIC davil_controller davil_rl)

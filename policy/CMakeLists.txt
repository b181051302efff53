# Where K comes from: the sources (fixed, OIC's uniform draw; stiffness_source) and the learned
# policy, for inference: the weights file, the training config it carries, the observation and
# the policy with its per-episode state (PolicyCore). Needs the shared
# vocabulary (robot/: state, stiffness bins), the plan (trajectory/) and the networks (rl/), but
# neither the controller (KDL, urdfdom, NLopt) nor MuJoCo nor the trainer.
add_library(davil_policy STATIC policy_file.cc train_config.cc observation.cc policy.cc policy_core.cc decision_clock.cc stiffness_source.cc)
target_include_directories(davil_policy PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_definitions(davil_policy PRIVATE DAVIL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(davil_policy PUBLIC davil_robot davil_trajectory davil_rl)

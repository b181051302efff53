# The learning library (no LCM, no simulator): MLPs, the multi-categorical action, the actor-
# critic network, observation normalisation, Adam, GAE + PPO. The weights file is in policy/.
add_library(davil_rl STATIC mlp.cc multi_categorical.cc actor_critic.cc running_norm.cc adam.cc ppo.cc)
target_include_directories(davil_rl PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(davil_rl PUBLIC Eigen3::Eigen)

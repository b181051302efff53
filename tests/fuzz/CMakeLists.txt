# libFuzzer targets (configured with -DDAVIL_FUZZ=ON and clang; tools/fuzz.sh does it): one per
# message type's decode path, one per process's handlers. Everything in this build is compiled
# with coverage instrumentation and AddressSanitizer.
set(DAVIL_FUZZ_TARGETS "")
foreach(type arm_state_t controller_status_t health_t plan_t stiffness_t task_request_t torque_command_t)
  add_executable(fuzz_decode_${type} fuzz_decode.cc)
  target_compile_definitions(fuzz_decode_${type} PRIVATE FUZZ_TYPE=${type})
  target_link_libraries(fuzz_decode_${type} PRIVATE davil_node)
  target_link_options(fuzz_decode_${type} PRIVATE -fsanitize=fuzzer,address)
  list(APPEND DAVIL_FUZZ_TARGETS fuzz_decode_${type})
endforeach()
foreach(node controller sim trajectory policy)
  add_executable(fuzz_node_${node} fuzz_node.cc)
  target_compile_definitions(fuzz_node_${node} PRIVATE FUZZ_NODE="${node}" DAVIL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_link_libraries(fuzz_node_${node} PRIVATE davil_controller_node davil_sim_node davil_trajectory_node davil_policy_node)
  target_link_options(fuzz_node_${node} PRIVATE -fsanitize=fuzzer,address)
  list(APPEND DAVIL_FUZZ_TARGETS fuzz_node_${node})
endforeach()
add_custom_target(fuzz_targets DEPENDS ${DAVIL_FUZZ_TARGETS})

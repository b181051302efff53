include(GoogleTest)

# One CTest label per test (README "Tests"): unit - seconds, no process or bus, the inner loop
# (tools/test.sh -L unit); integration - processes, LCM, whole episodes; slow - integration
# tests of a minute or more each (tools/test.sh -LE slow skips them). GoogleTest binaries not
# listed here are unit.
set(davil_slow_gtests test_task_fidelity test_episodes test_learning)
set(davil_integration_gtests test_lost_answer test_policy_rejoin)

# One GoogleTest binary from NAME.cc, linked to the given libraries, each test case a CTest test
# with this timeout (seconds) and its binary's labels.
function(davil_gtest name timeout)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main)
  set(labels unit)
  if(name IN_LIST davil_slow_gtests)
    set(labels slow)
  elseif(name IN_LIST davil_integration_gtests)
    set(labels integration)
  endif()
  gtest_discover_tests(${name} PROPERTIES TIMEOUT ${timeout} LABELS "${labels}")
endfunction()

# Unit and in-process tests.
foreach(t test_robot_model test_model_agreement test_gravity_hold test_objects)
  davil_gtest(${t} 300 davil_controller davil_sim davil_trajectory)
endforeach()

davil_gtest(test_task_fidelity 300 davil_env)
davil_gtest(test_control_laws 300 davil_env)
davil_gtest(test_controller_core 120 davil_env)
davil_gtest(test_braking_bound 60 davil_controller)
davil_gtest(test_cooperative_task 120 davil_env)
davil_gtest(test_stiffness_tank 120 davil_env)
davil_gtest(test_grasp_posture 120 davil_env)
davil_gtest(test_carry_posture 120 davil_env)
davil_gtest(test_load_feedforward 120 davil_env)
davil_gtest(test_bandwidth_cap 120 davil_env)
davil_gtest(test_command_guard 60 davil_sim)
davil_gtest(test_sim_core 60 davil_sim)
davil_gtest(test_rt_clock 60 davil_runtime)
davil_gtest(test_histogram 60 davil_runtime)
davil_gtest(test_flags 60 davil_runtime)
davil_gtest(test_safe_decode 60 davil_node)
davil_gtest(test_handler_guard 60 davil_node)
davil_gtest(test_state_stream 60 davil_runtime)
davil_gtest(test_episode_end 60 davil_episode)
# A task request acts on its second copy; the trajectory node on its own port (7877).
davil_gtest(test_task_confirmation 60 davil_trajectory_node davil_env)
davil_gtest(test_bus_url 60 davil_node)
# The controller and policy_server answer a lockstep republish of a state they answered (ports 7874, 7875).
davil_gtest(test_lost_answer 60 davil_controller_node davil_policy_node)
# A policy_server restarted mid-episode decides from the controller's K (port 7876).
davil_gtest(test_policy_rejoin 60 davil_policy_node davil_env)
davil_gtest(test_decision_clock 60 davil_policy)

# Multi-process tests: each starts the real process binaries on its own LCM port (ttl=0).
add_executable(test_sim_server_lcm test_sim_server_lcm.cc)
target_link_libraries(test_sim_server_lcm PRIVATE davil_controller davil_node GTest::gtest_main)
target_compile_definitions(test_sim_server_lcm PRIVATE SIM_SERVER_BIN="$<TARGET_FILE:sim_server>")
add_dependencies(test_sim_server_lcm sim_server)
gtest_discover_tests(test_sim_server_lcm PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE LABELS integration)

# The committed model files are exactly what the generator writes from DESIGN.md's facts.
add_test(NAME models_match_generator
  COMMAND sh -c "rm -rf gen_models_out && /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/gen_models.py --out gen_models_out && diff -r -x workspace.txt gen_models_out ${CMAKE_SOURCE_DIR}/models"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# MuJoCo's own model check (load, save, reload, compare) on every scene.
find_program(MUJOCO_TESTXML mujoco-testxml REQUIRED)
file(GLOB SCENES ${CMAKE_SOURCE_DIR}/models/scene_*.xml)
foreach(scene ${SCENES})
  get_filename_component(n ${scene} NAME_WE)
  # Each in its own directory: testxml saves and reloads its file in the working directory, so
  # two at once in one directory can read each other's half-written file (seen under -j2).
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/testxml_${n})
  add_test(NAME mujoco_testxml_${n} COMMAND ${MUJOCO_TESTXML} ${scene} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/testxml_${n})
  set_tests_properties(mujoco_testxml_${n} PROPERTIES FAIL_REGULAR_EXPRESSION "[Ee]rror")
endforeach()

# lcm-spy starts on Java 17 with our types on its classpath (headless X server).
add_test(NAME lcm_spy_finds_project_types
  COMMAND sh -c "xvfb-run -a timeout 8 ${CMAKE_SOURCE_DIR}/tools/launch/lcm-spy.sh --lcm-url 'udpm://239.255.76.67:7821?ttl=0'; true"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
file(GLOB LCM_TYPE_FILES ${CMAKE_SOURCE_DIR}/lcmtypes/*.lcm)
list(LENGTH LCM_TYPE_FILES N_LCM_TYPES)
set_tests_properties(lcm_spy_finds_project_types PROPERTIES
  PASS_REGULAR_EXPRESSION "Found ${N_LCM_TYPES} LCM types" ENVIRONMENT "DAVIL_BUILD_DIR=${CMAKE_BINARY_DIR}" TIMEOUT 60)

# Gravity compensation over LCM holds both arms (drift below 1e-3 rad) with our commands: none
# rejected, at least 4950 of the 5000 ticks ours and under 50 in the driver's fallback (which would
# hold as still on its own). Not 0: without real-time priority, a loaded 2-core machine can
# deschedule a process for over the driver's 20 ms staleness limit (seen: 2 fallback ticks in 1
# of 6 runs with `stress-ng --cpu 1`), and the fallback taking over then is the driver doing its job.
add_test(NAME hold_over_lcm
  COMMAND ${CMAKE_SOURCE_DIR}/tools/launch/hold.sh --lcm-url "udpm://239.255.76.67:7822?ttl=0")
set_tests_properties(hold_over_lcm PROPERTIES ENVIRONMENT "DAVIL_BUILD_DIR=${CMAKE_BINARY_DIR}"
  PASS_REGULAR_EXPRESSION "joint drift: [0-9.]+e-(0[4-9]|[1-9][0-9]) rad[^\n]*\ndriver: (49[5-9][0-9]|50[0-9][0-9]) of [0-9]+ ticks applied our command, 0 rejected, ([0-9]|[1-4][0-9]) in fallback" TIMEOUT 60 RUN_SERIAL TRUE)

# The README's main command, on its own port: a real-time pick-and-place with a tracking error
# under 5 cm and the chair placed.
add_test(NAME demo_pick_place_over_lcm
  COMMAND ${CMAKE_SOURCE_DIR}/tools/demo.sh --lcm-url "udpm://239.255.76.67:7823?ttl=0")
set_tests_properties(demo_pick_place_over_lcm PROPERTIES
  ENVIRONMENT "DAVIL_SKIP_SETUP=1;DAVIL_BUILD_DIR=${CMAKE_BINARY_DIR}"
  PASS_REGULAR_EXPRESSION "tracking error: 0\\.0[0-4][0-9]+[^\n]*\n[^\n]*: placed" TIMEOUT 120 RUN_SERIAL TRUE)

# The launcher refuses a URL that could leave the host, and a bad object is a clear error.
# It must fail and say why: the refusal message, not any failure (a crash would also fail).
add_test(NAME pick_place_rejects_ttl COMMAND bash -c "out=$(DAVIL_SKIP_SETUP=1 ${CMAKE_SOURCE_DIR}/tools/launch/pick_place.sh --lcm-url 'udpm://239.255.76.67:7824?ttl=1' 2>&1); rc=$?; echo \"$out\"; echo \"exit $rc\"")
set_tests_properties(pick_place_rejects_ttl PROPERTIES PASS_REGULAR_EXPRESSION "the LCM URL must carry exactly one ttl=0 \\(traffic stays on this host\\), not 'udpm://239.255.76.67:7824\\?ttl=1'\nexit 2")

# Every script's --help: usage, exit 0, nothing built, started or written.
add_test(NAME scripts_help COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts_help.sh)
set_tests_properties(scripts_help PROPERTIES ENVIRONMENT "DAVIL_BUILD_DIR=${CMAKE_BINARY_DIR}"
  PASS_REGULAR_EXPRESSION "scripts_help ok" TIMEOUT 300 RUN_SERIAL TRUE)
# The TTL is parsed, not pattern-matched: each of these is refused with the reason.
foreach(bad "ttl=05" "ttl=1&ttl=0" "ttl=0x1" "noquery")
  string(MAKE_C_IDENTIFIER "${bad}" id)
  set(u "udpm://239.255.76.67:7824?${bad}")
  if(bad STREQUAL "noquery")
    set(u "udpm://239.255.76.67:7824")
  endif()
  add_test(NAME launchers_parse_ttl_${id} COMMAND sh -c "for s in pick_place.sh replay.sh hold.sh; do f=${CMAKE_SOURCE_DIR}/tools/launch/$s; if [ $s = replay.sh ]; then $f ${CMAKE_SOURCE_DIR}/README.md --lcm-url '${u}'; else DAVIL_SKIP_SETUP=1 $f --lcm-url '${u}'; fi; echo \"exit $?\"; done")
  set_tests_properties(launchers_parse_ttl_${id} PROPERTIES
    PASS_REGULAR_EXPRESSION "pick_place.sh: the LCM URL must[^\n]*\nexit 2\n.*replay.sh: the LCM URL must[^\n]*\nexit 2\n.*hold.sh: the LCM URL must[^\n]*\nexit 2" TIMEOUT 30)
endforeach()
add_test(NAME episode_rejects_unknown_object COMMAND $<TARGET_FILE:episode> --object sofa)
set_tests_properties(episode_rejects_unknown_object PROPERTIES PASS_REGULAR_EXPRESSION "unknown object 'sofa': valid objects are")
# A method name that would break its CSV row is refused before any episode runs, and the CSV is not made.
add_test(NAME run_episodes_rejects_a_method_breaking_the_csv COMMAND sh -c "rm -f bad_method.csv; $<TARGET_FILE:run_episodes> --method a,b --csv bad_method.csv && echo 'FAIL: exit 0'; [ -e bad_method.csv ] && echo 'FAIL: the CSV was made'; true")
set_tests_properties(run_episodes_rejects_a_method_breaking_the_csv PROPERTIES
  PASS_REGULAR_EXPRESSION "--method 'a,b': a method name may not hold a comma" FAIL_REGULAR_EXPRESSION "FAIL:"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# Record an episode with lcm-logger, replay it with lcm-logplayer.
add_test(NAME log_and_replay COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/log_replay.sh)
set_tests_properties(log_and_replay PROPERTIES ENVIRONMENT "DAVIL_BUILD_DIR=${CMAKE_BINARY_DIR}"
  PASS_REGULAR_EXPRESSION "log replay ok" TIMEOUT 120 RUN_SERIAL TRUE)

davil_gtest(test_trajectory 60 davil_trajectory)
davil_gtest(test_qp_solver 300 davil_controller)
davil_gtest(test_episodes 600 davil_env)

add_executable(test_process_group test_process_group.cc)
target_link_libraries(test_process_group PRIVATE davil_env davil_trajectory_node davil_node GTest::gtest_main)
target_compile_definitions(test_process_group PRIVATE SIM_SERVER_BIN="$<TARGET_FILE:sim_server>"
  TRAJECTORY_BIN="$<TARGET_FILE:trajectory>" CONTROLLER_BIN="$<TARGET_FILE:controller>"
  POLICY_SERVER_BIN="$<TARGET_FILE:policy_server>")
add_dependencies(test_process_group sim_server trajectory controller policy_server)
gtest_discover_tests(test_process_group PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE LABELS integration)

davil_gtest(test_stiffness 60 davil_policy)

add_executable(test_plan_msg test_plan_msg.cc)
target_link_libraries(test_plan_msg PRIVATE davil_trajectory_node GTest::gtest_main)
# Calling lcm-gen's decode() directly lets GCC inline it and warn about its own msg_hash local.
target_compile_options(test_plan_msg PRIVATE -Wno-maybe-uninitialized)
gtest_discover_tests(test_plan_msg PROPERTIES TIMEOUT 60 LABELS unit)

davil_gtest(test_log_trace 60 davil_log_trace)
davil_gtest(test_no_alloc 120 davil_env)

# The launcher cleans up on Ctrl-C and when a process of the group dies.
add_test(NAME launcher_shutdown COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/launcher_shutdown.sh)
set_tests_properties(launcher_shutdown PROPERTIES ENVIRONMENT "DAVIL_BUILD_DIR=${CMAKE_BINARY_DIR}"
  PASS_REGULAR_EXPRESSION "launcher shutdown ok" TIMEOUT 180 RUN_SERIAL TRUE)

# Rendered frames decode as real, distinct images.
add_test(NAME render_frames
  COMMAND sh -c "rm -rf render_out && mkdir render_out && ${CMAKE_SOURCE_DIR}/tools/render.sh --object crate --ticks 1,4700 --out render_out && /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_png.py render_out/*.png"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(render_frames PROPERTIES ENVIRONMENT "DAVIL_BUILD_DIR=${CMAKE_BINARY_DIR}"
  PASS_REGULAR_EXPRESSION "2 PNG files ok" TIMEOUT 120)

# Parallel in-process episodes give exactly the lines of serial ones (timing columns aside).
# Both runs must exit 0 (the script fails on any error), not only print the right lines.
add_test(NAME run_episodes_jobs_deterministic COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_jobs_deterministic.sh $<TARGET_FILE:run_episodes>)
set_tests_properties(run_episodes_jobs_deterministic PROPERTIES TIMEOUT 180)

# run_episodes --csv: the columns in order, one row per episode, parses, --resume skips.
add_test(NAME run_episodes_csv COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_episode_csv.sh $<TARGET_FILE:run_episodes>)
set_tests_properties(run_episodes_csv PROPERTIES PASS_REGULAR_EXPRESSION "episode csv ok: 6 rows" TIMEOUT 120)

davil_gtest(test_rl 300 davil_policy)
davil_gtest(test_ppo_trust_region 120 davil_rl)
davil_gtest(test_plateau 60 davil_env)

add_executable(test_evaluation test_evaluation.cc)
target_link_libraries(test_evaluation PRIVATE davil_env GTest::gtest_main)
target_compile_definitions(test_evaluation PRIVATE DAVIL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(test_evaluation PROPERTIES TIMEOUT 60 LABELS unit)

davil_gtest(test_learning 300 davil_env)
davil_gtest(test_stiffness_choice 60 davil_env)
davil_gtest(test_scored_stiffness 120 davil_env)
davil_gtest(test_stiffness_steps 60 davil_env)
target_compile_definitions(test_scored_stiffness PRIVATE DAVIL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_compile_definitions(test_stiffness_choice PRIVATE DAVIL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_compile_definitions(test_learning PRIVATE DAVIL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# --rt: sim_server and controller under SCHED_FIFO with memory locked where permitted (else the
# launcher's warning); the episode completes either way.
add_test(NAME demo_rt_over_lcm
  COMMAND ${CMAKE_SOURCE_DIR}/tools/demo.sh --rt --lcm-url "udpm://239.255.76.67:7825?ttl=0")
set_tests_properties(demo_rt_over_lcm PROPERTIES
  ENVIRONMENT "DAVIL_SKIP_SETUP=1;DAVIL_BUILD_DIR=${CMAKE_BINARY_DIR}"
  PASS_REGULAR_EXPRESSION "real time: SCHED_FIFO[^\n]*\n(.*\n)*tracking error: 0\\.0[0-4][0-9]+[^\n]*\n[^\n]*: placed"
  SKIP_REGULAR_EXPRESSION "warning: --rt: real-time scheduling is not permitted" TIMEOUT 120 RUN_SERIAL TRUE)

# A second group on a live URL is refused by the launcher and by replay.sh, naming the live one.
add_test(NAME launchers_refuse_a_live_bus COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/live_bus_refused.sh)
set_tests_properties(launchers_refuse_a_live_bus PROPERTIES ENVIRONMENT "DAVIL_BUILD_DIR=${CMAKE_BINARY_DIR}"
  PASS_REGULAR_EXPRESSION "another process group is alive on [^\n]*: sim_server[^\n]*\n[^\n]*choose another URL[^\n]*\npick_place exit 2\nreplay.sh: a process group is alive[^\n]*sim_server[^\n]*\nreplay exit 2" TIMEOUT 30 RUN_SERIAL TRUE)

# --rt's fast bus: 1 kHz traffic on port + 1000 only, every 10th ARM_STATE and the 10 Hz status on
# the main bus, read back from lcm-logger files with log_info (port 7836, fast bus 8836).
add_test(NAME fast_bus_decimation COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fast_bus_decimation.sh)
set_tests_properties(fast_bus_decimation PROPERTIES ENVIRONMENT "DAVIL_BUILD_DIR=${CMAKE_BINARY_DIR}"
  PASS_REGULAR_EXPRESSION "fast bus ok" SKIP_REGULAR_EXPRESSION "fast bus skipped" TIMEOUT 120 RUN_SERIAL TRUE)

# bench/latency_floor.sh's messaging floor works: a 1 s ping-pong answers (nearly) every state (port 7865).
add_test(NAME lcm_pingpong_answers
  COMMAND sh -c "$<TARGET_FILE:lcm_pingpong> --role pong --seconds 2 --lcm-url 'udpm://239.255.76.67:7865?ttl=0' & $<TARGET_FILE:lcm_pingpong> --role ping --seconds 1 --lcm-url 'udpm://239.255.76.67:7865?ttl=0'; wait")
set_tests_properties(lcm_pingpong_answers PROPERTIES PASS_REGULAR_EXPRESSION "ping-pong: 999 ticks, [0-9]+ late, 9[0-9][0-9] replies" TIMEOUT 30)

# The evaluation protocol: 1 run == 2 shards (GNU parallel) merged == killed and resumed; the
# quick protocol end to end with its report and figures; log2csv of a live lockstep run equals
# the in-process trace (port 7827).
add_test(NAME evaluate_shards_merge_resume COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_evaluate_shards.sh $<TARGET_FILE:evaluate>)
set_tests_properties(evaluate_shards_merge_resume PROPERTIES PASS_REGULAR_EXPRESSION "evaluate shards ok" TIMEOUT 300)
add_test(NAME evaluate_quick COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_evaluate_quick.sh ${CMAKE_BINARY_DIR})
set_tests_properties(evaluate_quick PROPERTIES PASS_REGULAR_EXPRESSION "evaluate quick ok" TIMEOUT 900)
# tools/policy_diff.py: what a re-run may change (provenance) and what it may not (parameters, header).
add_test(NAME policy_diff COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_policy_diff.sh)
set_tests_properties(policy_diff PROPERTIES PASS_REGULAR_EXPRESSION "policy_diff ok" TIMEOUT 60)
# results/compliant/summary.md is what the committed episode CSVs say (tools/analysis/compliant_report.py).
add_test(NAME compliant_summary_matches_csv COMMAND sh -c "/usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/analysis/compliant_report.py ${CMAKE_SOURCE_DIR}/results/compliant/episodes.csv ${CMAKE_SOURCE_DIR}/results/eval/episodes.csv | diff - ${CMAKE_SOURCE_DIR}/results/compliant/summary.md && echo compliant summary in sync")
set_tests_properties(compliant_summary_matches_csv PROPERTIES PASS_REGULAR_EXPRESSION "compliant summary in sync" TIMEOUT 60)
# Each committed held-out summary is what its CSV says (tools/analysis/heldout_report.py).
add_test(NAME heldout_summaries_match_csv COMMAND sh -c "set -e; t=$(mktemp -d); for d in heldout heldout_v3 heldout_v4; do /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/analysis/heldout_report.py ${CMAKE_SOURCE_DIR}/results/$d/heldout.csv --out $t >/dev/null; diff $t/summary.md ${CMAKE_SOURCE_DIR}/results/$d/summary.md; done; rm -r $t; echo heldout summaries in sync")
set_tests_properties(heldout_summaries_match_csv PROPERTIES PASS_REGULAR_EXPRESSION "heldout summaries in sync" TIMEOUT 60)
# eval_report.py's statistics (paired comparison, shared episodes, object wins) on known data.
add_test(NAME eval_report_statistics COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_eval_report.py)
set_tests_properties(eval_report_statistics PROPERTIES PASS_REGULAR_EXPRESSION "eval_report statistics ok" TIMEOUT 60)
# The README's results section is what the committed episode CSV says (tools/analysis/eval_report.py).
add_test(NAME readme_results_match_csv COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/analysis/eval_report.py
  ${CMAKE_SOURCE_DIR}/results/eval --no-figures --check-readme ${CMAKE_SOURCE_DIR}/README.md)
set_tests_properties(readme_results_match_csv PROPERTIES PASS_REGULAR_EXPRESSION "readme results in sync" TIMEOUT 60)
add_test(NAME log2csv_live_equals_in_process COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_log2csv.sh ${CMAKE_BINARY_DIR})
set_tests_properties(log2csv_live_equals_in_process PROPERTIES PASS_REGULAR_EXPRESSION "log2csv ok" TIMEOUT 300)
# replay.sh --check: a lockstep log through a fresh controller, bit for bit; a changed one caught.
add_test(NAME replay_check_lockstep_log COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_replay.sh ${CMAKE_BINARY_DIR})
set_tests_properties(replay_check_lockstep_log PROPERTIES PASS_REGULAR_EXPRESSION "replay check ok" SKIP_RETURN_CODE 3 TIMEOUT 300)
# pick_place.sh --condition real, lockstep with a real policy, equals the in-process episode (port 7866).
add_test(NAME pick_place_real_condition_equals_in_process COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pick_place_real.sh ${CMAKE_BINARY_DIR})
set_tests_properties(pick_place_real_condition_equals_in_process PROPERTIES PASS_REGULAR_EXPRESSION "pick_place real ok" TIMEOUT 180)
add_test(NAME pick_place_braking_rows_equal_in_process COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pick_place_braking.sh ${CMAKE_BINARY_DIR})
set_tests_properties(pick_place_braking_rows_equal_in_process PROPERTIES PASS_REGULAR_EXPRESSION "pick_place braking ok" TIMEOUT 180)
# Two groups on one URL (the launcher's check bypassed): run ids keep them apart (port 7833).
add_test(NAME two_groups_on_one_url COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/two_groups_one_url.sh)
set_tests_properties(two_groups_on_one_url PROPERTIES ENVIRONMENT "DAVIL_BUILD_DIR=${CMAKE_BINARY_DIR}"
  PASS_REGULAR_EXPRESSION "two groups ok" TIMEOUT 150 RUN_SERIAL TRUE)
# A second publisher of the run's ARM_STATE: the launcher stops the group saying so (port 7834).
add_test(NAME second_arm_state_publisher_stops_the_group COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/second_publisher.sh)
set_tests_properties(second_arm_state_publisher_stops_the_group PROPERTIES ENVIRONMENT "DAVIL_BUILD_DIR=${CMAKE_BINARY_DIR}"
  PASS_REGULAR_EXPRESSION "second publisher ok" TIMEOUT 90 RUN_SERIAL TRUE)
# Fuzz: a flood of > 10,000 hostile messages/s on every channel, synthetic and mutated copies of
# the group's own packets, during a real-time 5 kg carry: nothing dies, the object is placed,
# tracking within 10 % of the calm run (ports 7835, 7838). And a flood of byte-identical replays
# during a lockstep carry leaves it bit-identical (port 7839).
foreach(case "crate;7835" "stool;7838")
  list(GET case 0 obj)
  list(GET case 1 port)
  add_test(NAME fuzz_flood_during_a_5kg_${obj}_carry COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_flood.sh ${obj} ${port})
  set_tests_properties(fuzz_flood_during_a_5kg_${obj}_carry PROPERTIES ENVIRONMENT "DAVIL_BUILD_DIR=${CMAKE_BINARY_DIR}"
    PASS_REGULAR_EXPRESSION "fuzz flood ok" TIMEOUT 200 RUN_SERIAL TRUE)
endforeach()
add_test(NAME replay_flood_leaves_a_lockstep_episode_bit_identical COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_flood.sh --replay crate 7839)
set_tests_properties(replay_flood_leaves_a_lockstep_episode_bit_identical PROPERTIES ENVIRONMENT "DAVIL_BUILD_DIR=${CMAKE_BINARY_DIR}"
  PASS_REGULAR_EXPRESSION "fuzz replay ok" TIMEOUT 300 RUN_SERIAL TRUE)
# Every kind (synthetic, replays, flips, truncations, appends) during a lockstep stool carry with
# its policy: bit-identical too (port 7837).
add_test(NAME hostile_flood_leaves_a_lockstep_episode_bit_identical COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_flood.sh --lockstep stool 7837)
set_tests_properties(hostile_flood_leaves_a_lockstep_episode_bit_identical PROPERTIES ENVIRONMENT "DAVIL_BUILD_DIR=${CMAKE_BINARY_DIR}"
  PASS_REGULAR_EXPRESSION "fuzz replay ok" TIMEOUT 300 RUN_SERIAL TRUE)
# A log recorded with both cores busy reaches the episode's end, real time and lockstep (port 7871).
add_test(NAME log_under_load_reaches_the_episode_end COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/log_complete.sh)
set_tests_properties(log_under_load_reaches_the_episode_end PROPERTIES ENVIRONMENT "DAVIL_BUILD_DIR=${CMAKE_BINARY_DIR}"
  PASS_REGULAR_EXPRESSION "log complete ok" TIMEOUT 300 RUN_SERIAL TRUE)
# libFuzzer (tools/fuzz.sh; its own clang build in build-fuzz/): every past finding and seed
# replayed once, then each target (7 decode paths, 4 processes' handlers) fuzzed for 6 s.
add_test(NAME fuzz_targets_6s_each COMMAND sh -c "${CMAKE_SOURCE_DIR}/tools/fuzz.sh --regressions && ${CMAKE_SOURCE_DIR}/tools/fuzz.sh --seconds 6")
set_tests_properties(fuzz_targets_6s_each PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)
# Three cells of the fault matrix (tools/analysis/fault_matrix.py; the whole matrix is results/faults/):
# the controller stopped 300 ms and the sim 2 s mid-carry hold the object and place it; the
# policy_server killed and restarted by hand, and the carry goes on (port 7891).
add_test(NAME fault_matrix_three_cells COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/analysis/fault_matrix.py
  --cells controller:stop300,sim_server:stop2000,policy_server:kill --port 7891)
set_tests_properties(fault_matrix_three_cells PROPERTIES ENVIRONMENT "DAVIL_BUILD_DIR=${CMAKE_BINARY_DIR}"
  PASS_REGULAR_EXPRESSION "fault matrix ok" TIMEOUT 300 RUN_SERIAL TRUE)
# tools/train_all.sh through GNU parallel (2 at a time) is bit-identical to one at a time.
add_test(NAME train_all_parallel_equals_serial COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_train_all_parallel.sh)
set_tests_properties(train_all_parallel_equals_serial PROPERTIES ENVIRONMENT "DAVIL_BUILD_DIR=${CMAKE_BINARY_DIR}"
  PASS_REGULAR_EXPRESSION "train_all parallel ok" TIMEOUT 300 RUN_SERIAL TRUE)

# The 10th-state contract of a fast bus: a 40 Hz policy is refused by the launcher and by
# policy_server; a 20 Hz one runs (ports 7962, 8962).
add_test(NAME decimated_bus_refuses_a_40hz_policy COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/decimated_bus_policy_rate.sh)
set_tests_properties(decimated_bus_refuses_a_40hz_policy PROPERTIES ENVIRONMENT "DAVIL_BUILD_DIR=${CMAKE_BINARY_DIR}"
  PASS_REGULAR_EXPRESSION "decimated bus contract ok" TIMEOUT 180 RUN_SERIAL TRUE)

# The reward audit's report on a fabricated CSV: exact cells.
add_test(NAME reward_audit_report COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_reward_audit_report.sh)
set_tests_properties(reward_audit_report PROPERTIES PASS_REGULAR_EXPRESSION "reward audit report ok" TIMEOUT 30)

# Group files: each kind of bad file is refused naming its line.
add_test(NAME group_file_errors COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_group_file.sh)
set_tests_properties(group_file_errors PROPERTIES ENVIRONMENT "DAVIL_BUILD_DIR=${CMAKE_BINARY_DIR}"
  PASS_REGULAR_EXPRESSION "group files ok" TIMEOUT 60)

# Labels of the tests above that are not GoogleTest cases: unit if listed here, slow if listed
# below, else integration. Real-time and two-core tests run alone (RUN_SERIAL).
set(davil_unit_tests models_match_generator pick_place_rejects_ttl group_file_errors reward_audit_report episode_rejects_unknown_object
    run_episodes_rejects_a_method_breaking_the_csv scripts_help
    eval_report_statistics readme_results_match_csv compliant_summary_matches_csv heldout_summaries_match_csv policy_diff)
set(davil_slow_tests evaluate_quick evaluate_shards_merge_resume fuzz_targets_6s_each fault_matrix_three_cells
    replay_flood_leaves_a_lockstep_episode_bit_identical hostile_flood_leaves_a_lockstep_episode_bit_identical log_under_load_reaches_the_episode_end
    train_all_parallel_equals_serial run_episodes_jobs_deterministic)
get_property(davil_tests DIRECTORY PROPERTY TESTS)
foreach(t ${davil_tests})
  if(t IN_LIST davil_unit_tests OR t MATCHES "^(mujoco_testxml_|launchers_parse_ttl_)")
    set_property(TEST ${t} PROPERTY LABELS unit)
  else()
    set_property(TEST ${t} PROPERTY LABELS integration)
  endif()
  if(t IN_LIST davil_slow_tests OR t MATCHES "^fuzz_flood_during_")
    set_property(TEST ${t} PROPERTY LABELS slow)
  endif()
endforeach()
set_tests_properties(lcm_pingpong_answers evaluate_quick PROPERTIES RUN_SERIAL TRUE)

# Two hosts (network namespaces joined by a veth pair, made and removed by the test; a skip
# where they cannot be made): a group from a group file, split robot PC / workstation.
foreach(mode lockstep rt stop)
  add_test(NAME two_hosts_${mode} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/two_hosts.sh ${mode})
  set_tests_properties(two_hosts_${mode} PROPERTIES ENVIRONMENT "DAVIL_BUILD_DIR=${CMAKE_BINARY_DIR}"
    PASS_REGULAR_EXPRESSION "two hosts ${mode} ok" SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL TRUE LABELS integration)
endforeach()

# The viewer: its frame of a logged lockstep state against the in-process render, a video from
# the log, and a live 1 kHz stream kept up with by dropping states (under Xvfb; ports 7966-7967).
add_test(NAME viewer_matches_render_and_keeps_up COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/viewer_check.sh)
set_tests_properties(viewer_matches_render_and_keeps_up PROPERTIES ENVIRONMENT "DAVIL_BUILD_DIR=${CMAKE_BINARY_DIR}"
  PASS_REGULAR_EXPRESSION "viewer ok" SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL TRUE LABELS integration)

# tests/mpc: the MPC loop's parts (mpc_unit_test) and in-process runs of the
# three tasks against the lockstep simulated robot (mpc_inprocess_test),
# label mpc; hrp2-mpc's command-line errors. Costs per test in each file.
include(${PROJECT_SOURCE_DIR}/offboard/solver/SolverArch.cmake)
hrp2_add_gtest(mpc_unit_test
  SOURCES mpc_unit_test.cpp
  LIBS hrp2_mpc
  LABEL mpc)
hrp2_solver_arch(mpc_unit_test)
hrp2_add_gtest(identified_model_test
  SOURCES identified_model_test.cpp
  LIBS hrp2_mpc
  LABEL mpc)
hrp2_solver_arch(identified_model_test)
hrp2_add_gtest(mpc_inprocess_test
  SOURCES mpc_inprocess_test.cpp
  LIBS hrp2_mpc
  LABEL mpc
  TIMEOUT 600)
hrp2_solver_arch(mpc_inprocess_test)

# hrp2-mpc: a bad flag or input is one line, exit code 2.
add_test(NAME hrp2_mpc_bad_flag COMMAND hrp2-mpc --iterations zero)
set_tests_properties(hrp2_mpc_bad_flag PROPERTIES LABELS mpc PASS_REGULAR_EXPRESSION "^hrp2-mpc: --iterations: .*\\(see --help\\)\n$")
add_test(NAME hrp2_mpc_bad_task COMMAND hrp2-mpc --task ${CMAKE_CURRENT_SOURCE_DIR}/bad_task.yaml)
set_tests_properties(hrp2_mpc_bad_task PROPERTIES LABELS mpc
  PASS_REGULAR_EXPRESSION "bad_task.yaml:6: term 'right_hand', field 'weight': expected a number, got 'lots'")
add_test(NAME hrp2_mpc_bad_target COMMAND hrp2-mpc --target right_hand=0.3,-0.3)
set_tests_properties(hrp2_mpc_bad_target PROPERTIES LABELS mpc PASS_REGULAR_EXPRESSION "--target 'right_hand=0.3,-0.3': the position is not three numbers")
add_test(NAME hrp2_mpc_bad_gains COMMAND hrp2-mpc --gains /nonexistent/gains.yaml)
set_tests_properties(hrp2_mpc_bad_gains PROPERTIES LABELS mpc PASS_REGULAR_EXPRESSION "gains file /nonexistent/gains.yaml: cannot be read")
# hrp2-mpc's last line: MPCSUMMARY, with the in-process robot's fields (a short run).
add_test(NAME hrp2_mpc_summary_line COMMAND hrp2-mpc --duration 0.1 --threads 2 --status off)
set_tests_properties(hrp2_mpc_summary_line PROPERTIES LABELS mpc TIMEOUT 300
  PASS_REGULAR_EXPRESSION "\nMPCSUMMARY task=whole_body_reaching link=inprocess cycles=[1-9][0-9]* errors=0 .* run_ok=1 robot_ok=1 robot_ticks=20 .*robot_fell=0 ")
# The in-process robot takes hrp2-rt's robot flags with their meaning: a
# scripted outage longer than a short T2 ends in the fallback, which stays.
add_test(NAME hrp2_mpc_inprocess_robot_flags COMMAND hrp2-mpc --duration 1.5 --threads 2 --status off
  --link-outage=0.5:500 --hold-after-ms=200 --fallback-after-ms=450)
set_tests_properties(hrp2_mpc_inprocess_robot_flags PROPERTIES LABELS mpc TIMEOUT 300
  PASS_REGULAR_EXPRESSION "\nMPCSUMMARY .* robot_mode=fallback .*robot_fallbacks=1 .*robot_last_trip=stale .*robot_outage_states_lost=[1-9]")
# ... and refuses them for another link (the robot there is hrp2-rt).
add_test(NAME hrp2_mpc_robot_flag_elsewhere COMMAND hrp2-mpc --link=dds --fallback=damping)
set_tests_properties(hrp2_mpc_robot_flag_elsewhere PROPERTIES LABELS mpc
  PASS_REGULAR_EXPRESSION "^hrp2-mpc: --fallback is the in-process robot's \\(--link=inprocess\\); give it to hrp2-rt\n$")
# ... a jittered link in lockstep (the lag of each answer τ + 10 ± 5 ms): tracked, delayed, standing.
add_test(NAME hrp2_mpc_inprocess_jittered_link COMMAND hrp2-mpc --duration 1.5 --threads 2 --status off
  --link-impairment=delay_ms=10,jitter_ms=5)
set_tests_properties(hrp2_mpc_inprocess_jittered_link PROPERTIES LABELS mpc TIMEOUT 300
  PASS_REGULAR_EXPRESSION "\nMPCSUMMARY .* robot_mode=tracking .*robot_impair_lost=0 robot_impair_overflow=0 robot_impair_delayed=[1-9][0-9]* .*robot_fell=0")

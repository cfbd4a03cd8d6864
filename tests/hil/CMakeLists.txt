# tests/hil/: the paper's experiments as hardware-in-the-loop substitute runs
# (simulated robot + hrp2-rt + hrp2-mpc over DDS), judged by hrp2-hil-eval.
add_subdirectory(eval)
if(NOT TARGET hrp2_dds OR NOT TARGET hrp2-mpc)
  message(STATUS "tests/hil: no DDS link or no solver in this build: HIL scenarios not registered")
  return()
endif()

# The paper's three experiments in lockstep: deterministic, asserted.
foreach(_s IN ITEMS upper_body whole_body multi_contact)
  add_test(NAME hil_${_s}_lockstep
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_scenario.sh ${_s} lockstep
            ${CMAKE_CURRENT_BINARY_DIR}/out/${_s}_lockstep --build ${PROJECT_BINARY_DIR})
  set_tests_properties(hil_${_s}_lockstep PROPERTIES LABELS hil TIMEOUT 300)
endforeach()

# The dead-solver path over real DDS with the real runtime (wall clock).
add_test(NAME hil_kill_restart_solver
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_restart_test.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/out/kill_restart)
set_tests_properties(hil_kill_restart_solver PROPERTIES LABELS hil TIMEOUT 120 RUN_SERIAL TRUE)

# tests/hil/: the paper's experiments and the outage runs as hardware-in-the-loop
# substitute tests: each is one `hrp2-launch run` of a shipped scenario
# (offboard/task/scenarios/), which starts the simulated robot, hrp2-rt and
# hrp2-mpc, gives them a DDS domain of their own (so ctest -j may run them in
# parallel), times the faults and judges the run; a failed criterion fails the test.
if(NOT TARGET hrp2-launch)
  message(STATUS "tests/hil: no hrp2-launch in this build (no DDS link): HIL scenarios not registered")
  return()
endif()
set(_out ${CMAKE_CURRENT_BINARY_DIR}/out)
set(_shipped ${PROJECT_SOURCE_DIR}/offboard/model/identified/realistic.yaml)

# hrp2_hil_test(NAME SCENARIO LABELS "a;b" [SERIAL] [TIMEOUT s] [ARGS ...]): hrp2-launch run SCENARIO ARGS.
function(hrp2_hil_test name scenario)
  cmake_parse_arguments(A "SERIAL" "TIMEOUT" "LABELS;ARGS" ${ARGN})
  if(NOT A_TIMEOUT)
    set(A_TIMEOUT 300)
  endif()
  add_test(NAME ${name} COMMAND $<TARGET_FILE:hrp2-launch> run ${scenario} --out ${_out}/${name} ${A_ARGS})
  set_tests_properties(${name} PROPERTIES LABELS "${A_LABELS}" TIMEOUT ${A_TIMEOUT})
  if(A_SERIAL)
    # The wall clock: a run must have the machine's two cores to itself.
    set_tests_properties(${name} PROPERTIES RUN_SERIAL TRUE)
  endif()
endfunction()

# The paper's three experiments in lockstep: deterministic, asserted.
foreach(_s IN ITEMS upper_body whole_body multi_contact)
  hrp2_hil_test(hil_${_s}_lockstep ${_s} LABELS hil)
endforeach()

# The same three on the realistic robot (drivers/sim plant=realistic: gains,
# mass, friction, noise, latency the solver does not know), the solver on the
# model identified on it first, the paper's way (hrp2-sysid flow: about 4
# minutes of CPU, 2 of wall clock on two quiet cores, once, shared by the
# three through a fixture). Label `slow`: `make test` leaves them out (CI's
# budget), `make test-slow` runs them.
set(_ident_dir ${_out}/identify_realistic)
add_test(NAME hil_identify_realistic
  COMMAND $<TARGET_FILE:hrp2-sysid> flow --sim plant=realistic --out ${_ident_dir} --threads 2)
# Passes when every gain comes out within 20 % of the plant's truth, their
# mean within 5 % and the mass within 1 % (measured: 11.45 %, 1.51 %, 0.14 %;
# before the mass came first and outliers were refitted, 535.66 % and 15.02 %).
set_tests_properties(hil_identify_realistic PROPERTIES LABELS "hil;slow" TIMEOUT 3600 FIXTURES_SETUP identified_realistic
  PASS_REGULAR_EXPRESSION "RESULT identify .*gains_max_error_pct=1?[0-9]\\.[0-9]+ gains_mean_error_pct=[0-4]\\.[0-9]+ mass_error_pct=0\\.[0-9]+")
foreach(_s IN ITEMS upper_body whole_body multi_contact)
  hrp2_hil_test(hil_${_s}_realistic_identified_lockstep ${_s} LABELS "hil;slow" TIMEOUT 600
    ARGS --plant realistic --model ${_ident_dir}/gains.yaml)
  set_tests_properties(hil_${_s}_realistic_identified_lockstep PROPERTIES FIXTURES_REQUIRED identified_realistic)
endforeach()

# The nominal robot on the wall clock (the stiff position-servoed HRP-2 on
# the solver's own model, as the real one is): whole-body reaching and
# multi-contact, back since the start kick was fixed at its root (a settled
# plant held on its servos' targets, the policies sent while the robot waits
# all starting where the first does: README "A foot kicked at the start";
# 31 of 31 runs each since). Upper-body reaching on it stays with make
# hil-repeat until its hip-yaw ringing is fixed (23 of 25 since: one run
# in ten or so would turn make test red). Upper-body reaching on make run's robot
# instead, beside the whole-body one:
foreach(_s IN ITEMS whole_body multi_contact)
  hrp2_hil_test(hil_${_s}_wallclock ${_s} LABELS "hil;wallclock" SERIAL ARGS --clock wallclock)
endforeach()
hrp2_hil_test(hil_upper_body_realistic_identified_wallclock upper_body LABELS "hil;wallclock" SERIAL
  ARGS --clock wallclock --plant realistic --model ${_shipped})

# The realistic robot on the wall clock, the solver on the model shipped in
# offboard/model/identified/realistic.yaml (identified on this plant by the
# command in its header; tests/sysid's sysid_shipped_model_matches_the_plant
# fails when the plant's preset moves away from it): whole-body reaching with
# balance in hrp2-rt (--hal=sim), and over the hardware's code path
# (hrp2-sim <-> hrp2-vdrives <-> CAN <-> --hal=can, IMU and F/T beside the bus).
hrp2_hil_test(hil_whole_body_realistic_identified_wallclock whole_body LABELS "hil;wallclock" SERIAL
  ARGS --clock wallclock --plant realistic --model ${_shipped})
if(TARGET hrp2-vdrives)
  hrp2_hil_test(hil_whole_body_realistic_identified_can whole_body LABELS "hil;wallclock;can" SERIAL
    ARGS --clock wallclock --robot can --plant realistic --model ${_shipped})
endif()

# Making and breaking contacts (issue 21), experiment 1: step forward, then
# reach 1.0 m ahead (standing, the robot falls on that target:
# standing_reach_far). Lockstep, on the nominal robot and on make run's.
hrp2_hil_test(hil_step_to_reach_lockstep step_to_reach LABELS hil)
hrp2_hil_test(hil_step_to_reach_realistic_identified_lockstep step_to_reach LABELS hil
  ARGS --plant realistic --model ${_shipped})

# Outages (issue 13). A pause in lockstep is simulated time in which no
# policy reaches the robot (a link_outage fault: repeatable); the runtime
# holds, resumes by itself and the experiment passes; past T2 the fallback stays.
foreach(_s IN ITEMS pause_500ms pause_1000ms pause_1900ms pause_past_t2)
  hrp2_hil_test(hil_${_s}_lockstep ${_s} LABELS "hil;outage")
endforeach()
# The solver killed (SIGKILL at a task time) while the robot stands: it is
# still up 30 s later, through a push of 100 N for 0.2 s at the waist during
# the fallback. Lockstep waits 10 s of real time for the dead solver before
# its clock runs on. The wall-clock ones on make run's robot.
foreach(_s IN ITEMS whole_body multi_contact)
  hrp2_hil_test(hil_fallback_${_s}_lockstep fallback_${_s} LABELS "hil;outage")
  hrp2_hil_test(hil_fallback_${_s}_wallclock fallback_${_s}_wallclock LABELS "hil;outage;wallclock" SERIAL)
endforeach()
# A real 1 s stall of hrp2-mpc (SIGSTOP, SIGCONT) on the wall clock.
hrp2_hil_test(hil_pause_solver_wallclock pause_solver LABELS "hil;outage;wallclock" SERIAL)

# The dead-peer path over real DDS with the real runtime (wall clock): a
# killed solver, the fallback, a restarted solver that is not heard until
# the re-arm (kill_restart_test.cpp).
add_executable(hil_kill_restart_test kill_restart_test.cpp)
target_link_libraries(hil_kill_restart_test PRIVATE hrp2_launch GTest::gtest GTest::gtest_main)
target_compile_definitions(hil_kill_restart_test PRIVATE HRP2_BIN_RT="$<TARGET_FILE:hrp2-rt>" HRP2_BIN_MPC="$<TARGET_FILE:hrp2-mpc>")
hrp2_target_defaults(hil_kill_restart_test)
add_test(NAME hil_kill_restart_solver COMMAND hil_kill_restart_test)
set_tests_properties(hil_kill_restart_solver PROPERTIES LABELS hil TIMEOUT 120 RUN_SERIAL TRUE)

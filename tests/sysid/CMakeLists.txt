# tests/sysid: hrp2-sysid on data from the simulated robot. The 30-joint
# identification replays ~70 s of excitation in MuJoCo a few dozen times per
# joint, with each joint's friction and the latency scan: several minutes of
# CPU on two threads (on a shared, loaded 2-core VM it ran past 15 minutes
# of wall clock, hence the timeout).
hrp2_add_gtest(sysid_test
  SOURCES sysid_test.cpp
  LIBS hrp2_sysid hrp2_sim_backend
  LABEL sysid TIMEOUT 2400)

# The identified model make run ships (offboard/model/identified/
# realistic.yaml) still fits the realistic plant: the judge reads the
# plant's truth, and a change to the realistic preset (or to the HAL's
# gain estimates) that leaves the file behind fails here, in seconds. The
# thresholds are hil_identify_realistic's (tests/hil).
add_test(NAME sysid_shipped_model_matches_the_plant
  COMMAND $<TARGET_FILE:hrp2-sysid> judge --sim plant=realistic
          --model ${PROJECT_SOURCE_DIR}/offboard/model/identified/realistic.yaml)
set_tests_properties(sysid_shipped_model_matches_the_plant PROPERTIES LABELS sysid TIMEOUT 60
  PASS_REGULAR_EXPRESSION "RESULT identify .*gains_max_error_pct=1?[0-9]\\.[0-9]+ gains_mean_error_pct=[0-4]\\.[0-9]+ mass_error_pct=0\\.[0-9]+")

# hrp2-sysid flow's bad input and its reuse rule (seconds; the flow's
# identification is tests/hil's hil_identify_realistic).
hrp2_add_gtest(sysid_flow_test
  SOURCES flow_test.cpp
  LIBS hrp2_sysid_sim
  LABEL sysid)
target_compile_definitions(sysid_flow_test PRIVATE
  HRP2_SHIPPED_MODEL="${PROJECT_SOURCE_DIR}/offboard/model/identified/realistic.yaml")

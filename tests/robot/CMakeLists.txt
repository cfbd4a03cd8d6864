# tests/robot: the robot assembled (rt/robot): its options and their one
# validation, the link's time gates as decorators (the lockstep cadence,
# scripted outages, link impairment) alone and around a running Runtime, the summary of a
# run. Label runtime (the ThreadSanitizer tree runs it too).
hrp2_add_gtest(robot_test
  SOURCES lockstep_cadence_test.cpp lockstep_link_test.cpp link_outage_test.cpp link_impairment_test.cpp runtime_options_test.cpp robot_summary_test.cpp ${HRP2_ALLOC_INTERPOSER}
  LIBS hrp2_robot CLI11::CLI11
  LABEL runtime
  TIMEOUT 180)

# tests/launch: scenario files (offboard/scenario) and the launcher's parts
# (offboard/launch): parsing and its errors, target schedules, the command
# lines a run starts, DDS domain leases, child processes, and hrp2-launch
# itself stopped by SIGINT mid-run.
if(NOT TARGET hrp2_launch)
  return()
endif()
hrp2_add_gtest(scenario_test SOURCES scenario_test.cpp LIBS hrp2_scenario LABEL launch)
hrp2_add_gtest(launch_test SOURCES launch_parts_test.cpp LIBS hrp2_launch LABEL launch)
target_compile_definitions(launch_test PRIVATE HRP2_LAUNCH_BIN="$<TARGET_FILE:hrp2-launch>")

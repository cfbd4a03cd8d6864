# rt/robot/: the robot assembled (hrp2_robot): its settings and their one
# command-line binding (RuntimeOptions), the time gates around its link (the
# lockstep cadence, scripted outages, link impairment) as decorators of the policy source and
# the state sink, the Runtime on what they give, and the summary of its run.
# It builds on rt/runtime; hrp2-rt (rt/app) and the in-process robot
# (offboard/mpc) use it; drivers/ do not.
add_library(hrp2_robot
  lockstep_cadence.cpp
  lockstep_link.cpp
  link_outage.cpp
  link_impairment.cpp
  link_gates.cpp
  runtime_options.cpp
  robot.cpp
  robot_summary.cpp)
target_include_directories(hrp2_robot PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hrp2_robot PUBLIC hrp2_runtime PRIVATE CLI11::CLI11)
hrp2_target_defaults(hrp2_robot)

# rt/runtime/: the robot-side runtime (hrp2_runtime): the RT tick composed
# with the HAL and policies, the receiver and publisher threads, the
# watchdog, the lockstep cadence and the built-in policy sources. It builds
# on rt/core, hal/, policy/ and rt/estimator/; drivers/ do not include it; rt/app and
# offboard/mpc (the in-process robot) do.
add_library(hrp2_runtime
  watchdog.cpp
  fallback.cpp
  link_outage.cpp
  policy_receiver.cpp
  state_publisher.cpp
  runtime.cpp
  runtime_summary.cpp
  policy_sources.cpp
  lockstep_cadence.cpp)
target_include_directories(hrp2_runtime PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hrp2_runtime PUBLIC hrp2_rtcore hrp2_hal hrp2_policy hrp2_estimator)
hrp2_target_defaults(hrp2_runtime)

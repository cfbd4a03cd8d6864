# rt/runtime/: the robot-side runtime (hrp2_runtime): the RT tick composed
# with the HAL and policies, the receiver and publisher threads, the
# watchdog and the built-in policy sources. It builds on rt/core, hal/,
# policy/ and rt/estimator/; rt/robot assembles it; drivers/ do not include it.
add_library(hrp2_runtime
  watchdog.cpp
  fallback.cpp
  policy_receiver.cpp
  state_publisher.cpp
  runtime.cpp
  policy_sources.cpp)
target_include_directories(hrp2_runtime PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hrp2_runtime PUBLIC hrp2_rtcore hrp2_hal hrp2_policy hrp2_estimator)
hrp2_target_defaults(hrp2_runtime)

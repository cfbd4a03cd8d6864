# rt/: the real-time core (hrp2_rtcore: no dependencies), the runtime that
# composes it with the HAL and policies (hrp2_runtime), and hrp2-rt.
add_library(hrp2_rtcore
  clock.cpp
  latency_histogram.cpp
  periodic_loop.cpp
  alloc_guard.cpp)
target_include_directories(hrp2_rtcore PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hrp2_rtcore PUBLIC Threads::Threads)
hrp2_target_defaults(hrp2_rtcore)

# The malloc/new interposer: an object library so it is always linked in.
# Sanitizers interpose these themselves, so it is empty under them.
add_library(hrp2_alloc_interposer OBJECT alloc_interposer.cpp)
target_include_directories(hrp2_alloc_interposer PUBLIC ${PROJECT_SOURCE_DIR})
hrp2_target_defaults(hrp2_alloc_interposer)
if(HRP2_SANITIZE)
  set(HRP2_ALLOC_INTERPOSER "" CACHE INTERNAL "")
else()
  set(HRP2_ALLOC_INTERPOSER $<TARGET_OBJECTS:hrp2_alloc_interposer> CACHE INTERNAL "")
endif()

# The runtime: the RT loop composed with the HAL, policies and telemetry.
add_library(hrp2_runtime
  watchdog.cpp
  policy_receiver.cpp
  state_publisher.cpp
  runtime.cpp
  policy_sources.cpp
  lockstep_cadence.cpp)
target_include_directories(hrp2_runtime PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hrp2_runtime PUBLIC hrp2_rtcore hrp2_hal hrp2_policy)
hrp2_target_defaults(hrp2_runtime)

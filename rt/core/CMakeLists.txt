# rt/core/: the real-time foundation (hrp2_rtcore): errors, clocks, the
# periodic loop, the lock-free triple buffer and SPSC ring, the latency
# histogram and the allocation guard. It depends on nothing in the project;
# hal/, policy/, drivers/ and offboard/ build on it.
add_library(hrp2_rtcore
  clock.cpp
  latency_histogram.cpp
  periodic_loop.cpp
  alloc_guard.cpp
  spec_args.cpp
  summary_line.cpp
  input_file.cpp)
target_include_directories(hrp2_rtcore PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hrp2_rtcore PUBLIC Threads::Threads)
hrp2_target_defaults(hrp2_rtcore)

# The malloc/new counting: an object library so it is always linked in. The
# interposer in plain builds; under ThreadSanitizer or AddressSanitizer, which
# interpose these themselves, the sanitizer's malloc/free hooks (the same
# counts); none in the fuzz tree.
if(HRP2_SANITIZE STREQUAL "thread" OR HRP2_SANITIZE STREQUAL "address")
  add_library(hrp2_alloc_interposer OBJECT alloc_sanitizer_hooks.cpp)
else()
  add_library(hrp2_alloc_interposer OBJECT alloc_interposer.cpp)
endif()
target_include_directories(hrp2_alloc_interposer PUBLIC ${PROJECT_SOURCE_DIR})
hrp2_target_defaults(hrp2_alloc_interposer)
if(HRP2_SANITIZE STREQUAL "fuzzer")
  set(HRP2_ALLOC_INTERPOSER "" CACHE INTERNAL "")
else()
  set(HRP2_ALLOC_INTERPOSER $<TARGET_OBJECTS:hrp2_alloc_interposer> CACHE INTERNAL "")
endif()

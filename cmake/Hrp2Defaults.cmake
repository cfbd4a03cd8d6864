# Project-wide compile settings: hrp2_target_defaults(<target>) applies the
# warning set (errors when HRP2_WERROR) and the sanitizer of the build.
set(HRP2_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
    -Wold-style-cast -Wcast-align -Wdouble-promotion
    -Wformat=2 -Wimplicit-fallthrough)

if(HRP2_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -g)
  add_link_options(-fsanitize=thread)
elseif(HRP2_SANITIZE STREQUAL "address")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
elseif(HRP2_SANITIZE STREQUAL "fuzzer")
  # libFuzzer's coverage in every library; the harnesses link -fsanitize=fuzzer.
  add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
elseif(NOT HRP2_SANITIZE STREQUAL "")
  message(FATAL_ERROR "HRP2_SANITIZE must be thread, address, fuzzer or empty, not '${HRP2_SANITIZE}'")
endif()

function(hrp2_target_defaults tgt)
  get_target_property(_type ${tgt} TYPE)
  if(_type STREQUAL "INTERFACE_LIBRARY")
    return()
  endif()
  target_compile_options(${tgt} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:${HRP2_WARNINGS}>)
  if(HRP2_WERROR)
    target_compile_options(${tgt} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-Werror>)
  endif()
endfunction()

# hrp2_add_gtest(<name> SOURCES ... LIBS ... LABEL <label> [TIMEOUT s])
# (One label: gtest_discover_tests in CMake 3.25 splits a list of labels.)
# One GoogleTest executable registered with ctest as one test per TEST().
function(hrp2_add_gtest name)
  cmake_parse_arguments(A "" "TIMEOUT;LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${A_SOURCES})
  target_link_libraries(${name} PRIVATE ${A_LIBS} GTest::gtest GTest::gtest_main)
  hrp2_target_defaults(${name})
  if(NOT A_TIMEOUT)
    set(A_TIMEOUT 120)
  endif()
  # Under qemu-user (a cross build's tests here) a test can tell, and leave
  # out what the emulator itself disturbs (runtime_fixtures.h: page faults).
  set(_env "")
  if(CMAKE_CROSSCOMPILING_EMULATOR)
    set(_env ENVIRONMENT HRP2_UNDER_EMULATOR=1)
  endif()
  gtest_discover_tests(${name}
    PROPERTIES LABELS ${A_LABEL} TIMEOUT ${A_TIMEOUT} ${_env}
    DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60)
endfunction()

# Stress tests scale their iteration counts down under qemu-user emulation
# (cross builds), where busy-waiting threads run orders of magnitude slower.
if(CMAKE_CROSSCOMPILING)
  add_compile_definitions(HRP2_STRESS_DIVISOR=10)
else()
  add_compile_definitions(HRP2_STRESS_DIVISOR=1)
endif()

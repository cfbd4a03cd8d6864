# Whole-body MPC for the HRP-2: the build.
#
# Two halves share this tree. The onboard half (rt/, hal/, policy/,
# drivers/can, drivers/dds) has no MuJoCo dependency and is what
# toolchain/ cross-compiles. The offboard half (offboard/, drivers/sim)
# links MuJoCo 2.2.2 and is built only when HRP2_OFFBOARD is ON.
cmake_minimum_required(VERSION 3.22)
project(hrp2_wbmpc VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(HRP2_WERROR    "Treat warnings as errors" ON)
option(HRP2_OFFBOARD  "Build the MuJoCo-based solver and simulator" ON)
option(HRP2_WITH_DDS  "Build the Cyclone DDS link" ON)
option(HRP2_WITH_CAN  "Build the SocketCAN CiA 402 driver" ON)
option(HRP2_BENCH     "Build Google Benchmark targets" ON)
set(HRP2_SANITIZE "" CACHE STRING "Sanitizer for the whole build: thread | address | (empty)")
# The fuzz tree (make fuzz, tests/fuzz): clang, ASan + UBSan + libFuzzer, and
# only what the harnesses need (no solver, no binaries, no other tests).
option(HRP2_FUZZ      "Build the libFuzzer harnesses only (clang)" OFF)
if(HRP2_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HRP2_FUZZ needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14)")
  endif()
  set(HRP2_OFFBOARD OFF CACHE BOOL "" FORCE)
  set(HRP2_BENCH OFF CACHE BOOL "" FORCE)
  set(HRP2_SANITIZE fuzzer CACHE STRING "" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(Hrp2Defaults)

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)

enable_testing()
find_package(GTest REQUIRED)
include(GoogleTest)

if(HRP2_OFFBOARD)
  include(Hrp2MuJoCo)
elseif(HRP2_FUZZ)
  find_package(mujoco 2.2.2 QUIET)   # --sim= names MuJoCo scenes: fuzzed where MuJoCo is installed
  if(mujoco_FOUND)
    include(Hrp2MuJoCo)
  endif()
endif()

# Folders by concern, in layer order: each includes only the layers above
# it in this list (README.md, "Repository"). Each owns its CMakeLists.txt.
add_subdirectory(rt/core)      # the real-time foundation
add_subdirectory(hal)          # the robot description and the HAL interface
add_subdirectory(policy)       # policies, validation, messages, link seams
add_subdirectory(rt/estimator) # the onboard base estimator (IMU, leg kinematics, contacts)
add_subdirectory(rt/runtime)   # the robot-side runtime (tick, receiver, watchdog)
add_subdirectory(rt/robot)     # the robot assembled: its options, its link's time gates, its runtime
add_subdirectory(drivers)      # CAN, DDS, shared memory, the MuJoCo plant
if(HRP2_OFFBOARD)
  add_subdirectory(offboard)   # model, solver, costs, tasks, MPC, sysid, render
endif()
if(HRP2_FUZZ)
  if(TARGET mujoco::mujoco)
    add_subdirectory(offboard/model)  # the scene names --sim= takes (tests/fuzz)
  endif()
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(rt/app)       # the binaries, once every backend target exists
add_subdirectory(tests)

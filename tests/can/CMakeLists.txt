# tests/can/: the CiA 402 driver against the virtual drives (socketpairs,
# label can) and on a real kernel CAN stack in a qemu VM (label vcan).
if(NOT TARGET hrp2_can)
  return()  # HRP2_WITH_CAN=OFF
endif()

hrp2_add_gtest(can_unit_test
  SOURCES can_protocol_test.cpp can_transport_test.cpp vdrive_test.cpp external_plant_test.cpp
  LIBS hrp2_can hrp2_can_vdrives
  LABEL can)
target_compile_definitions(can_unit_test PRIVATE HRP2_UNDER_QEMU_USER=$<BOOL:${CMAKE_CROSSCOMPILING}>)
hrp2_add_gtest(can_master_test
  SOURCES can_master_test.cpp
  LIBS hrp2_can_backend
  LABEL can
  TIMEOUT 300)
hrp2_add_gtest(can_vdrives_process_test
  SOURCES vdrives_process_test.cpp
  LIBS hrp2_can_backend
  LABEL can)
target_compile_definitions(can_vdrives_process_test PRIVATE HRP2_VDRIVES_PATH="$<TARGET_FILE:hrp2-vdrives>"
  HRP2_UNDER_QEMU_USER=$<BOOL:${CMAKE_CROSSCOMPILING}>)
add_dependencies(can_vdrives_process_test hrp2-vdrives)
hrp2_add_gtest(can_alloc_test
  SOURCES can_alloc_test.cpp ${HRP2_ALLOC_INTERPOSER}
  LIBS hrp2_can_backend
  LABEL can)

# The real-kernel test: x86-64 guest binaries, so not in the aarch64 cross
# build (qemu-system-aarch64 is not among the VM packages).
add_library(hrp2_candump_log STATIC vm/candump_log.cpp)
target_link_libraries(hrp2_candump_log PUBLIC hrp2_can)
hrp2_target_defaults(hrp2_candump_log)
hrp2_add_gtest(can_log_check_test
  SOURCES vm/candump_log_test.cpp
  LIBS hrp2_candump_log hrp2_can_vdrives
  LABEL can)
if(NOT CMAKE_CROSSCOMPILING)
  add_executable(can-vm-selftest vm/can_vm_selftest.cpp ${HRP2_ALLOC_INTERPOSER})
  target_link_libraries(can-vm-selftest PRIVATE hrp2_can_backend)
  hrp2_target_defaults(can-vm-selftest)
  add_executable(can-log-check vm/can_log_check_main.cpp)
  target_link_libraries(can-log-check PRIVATE hrp2_candump_log)
  hrp2_target_defaults(can-log-check)
  add_test(NAME can_vcan_qemu
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/vm/run_vcan_vm.sh
      $<TARGET_FILE:hrp2-vdrives> $<TARGET_FILE:can-vm-selftest> $<TARGET_FILE:can-log-check>
      ${CMAKE_CURRENT_BINARY_DIR}/vcan-vm)
  set_tests_properties(can_vcan_qemu PROPERTIES LABELS vcan SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()

# hrp2-can-bench: per-tick driver time and frames per cycle (make bench).
if(HRP2_BENCH)
  add_executable(hrp2-can-bench can_tick_bench.cpp)
  target_link_libraries(hrp2-can-bench PRIVATE hrp2_can_vdrives GTest::gtest)
  hrp2_target_defaults(hrp2-can-bench)
endif()

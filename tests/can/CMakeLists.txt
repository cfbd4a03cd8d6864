# tests/can/: the CiA 402 driver against the virtual drives (socketpairs,
# label can) and on a real kernel CAN stack in a qemu VM (label vcan).
if(NOT TARGET hrp2_can)
  return()  # HRP2_WITH_CAN=OFF
endif()

hrp2_add_gtest(can_unit_test
  SOURCES can_protocol_test.cpp can_transport_test.cpp vdrive_test.cpp
  LIBS hrp2_can hrp2_can_vdrives
  LABEL can)
hrp2_add_gtest(can_master_test
  SOURCES can_master_test.cpp
  LIBS hrp2_can_backend
  LABEL can
  TIMEOUT 300)
hrp2_add_gtest(can_alloc_test
  SOURCES can_alloc_test.cpp ${HRP2_ALLOC_INTERPOSER}
  LIBS hrp2_can_backend
  LABEL can)

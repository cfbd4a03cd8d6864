# tests/dds/: the DDS link. Every test uses drivers/dds/config/loopback.xml
# and its own domain id (test_domains.h), so ctest -j runs them in parallel.
set(_dds_defs
  HRP2_DDS_CONFIG_DIR="${HRP2_DDS_CONFIG_DIR}"
  HRP2_DDS_SECURITY_DIR="${HRP2_DDS_SECURITY_DIR}"
  HRP2_EMULATOR="${CMAKE_CROSSCOMPILING_EMULATOR}")

hrp2_add_gtest(dds_link_test
  SOURCES link_test.cpp
  LIBS hrp2_dds
  LABEL dds)
target_compile_definitions(dds_link_test PRIVATE ${_dds_defs})

hrp2_add_gtest(dds_codec_test
  SOURCES codec_test.cpp
  LIBS hrp2_dds
  LABEL dds)
target_compile_definitions(dds_codec_test PRIVATE ${_dds_defs})

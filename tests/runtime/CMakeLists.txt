hrp2_add_gtest(runtime_test
  SOURCES watchdog_test.cpp runtime_test.cpp ${HRP2_ALLOC_INTERPOSER}
  LIBS hrp2_runtime
  LABEL runtime
  TIMEOUT 180)

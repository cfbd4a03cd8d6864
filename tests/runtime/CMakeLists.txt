hrp2_add_gtest(runtime_test
  SOURCES watchdog_test.cpp runtime_test.cpp outage_test.cpp receiver_order_test.cpp policy_sources_test.cpp state_publisher_test.cpp start_hold_test.cpp ${HRP2_ALLOC_INTERPOSER}
  LIBS hrp2_runtime
  LABEL runtime
  TIMEOUT 180)

add_test(NAME hrp2_rt_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:hrp2-rt> $<TARGET_FILE:hrp2-policy>)
set_tests_properties(hrp2_rt_cli PROPERTIES LABELS runtime TIMEOUT 180
  ENVIRONMENT "HRP2_EMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}")

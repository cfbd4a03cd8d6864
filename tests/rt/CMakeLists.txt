hrp2_add_gtest(rt_primitives_test
  SOURCES triple_buffer_test.cpp spsc_ring_test.cpp latency_histogram_test.cpp spec_args_test.cpp summary_line_test.cpp
  LIBS hrp2_rtcore
  LABEL rt)
# The allocation counting (the interposer, or a sanitizer's hooks) counts.
hrp2_add_gtest(alloc_guard_test
  SOURCES alloc_guard_test.cpp ${HRP2_ALLOC_INTERPOSER}
  LIBS hrp2_rtcore
  LABEL rt)

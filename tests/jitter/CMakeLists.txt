# The jitter smoke check (the full one is `make jitter`). Timing under
# qemu-user emulation means nothing, so the cross build leaves it out.
if(CMAKE_CROSSCOMPILING)
  return()
endif()
add_test(NAME jitter_smoke COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/jitter.sh $<TARGET_FILE:hrp2-rt> --smoke)
set_tests_properties(jitter_smoke PROPERTIES LABELS jitter TIMEOUT 120 RUN_SERIAL TRUE)

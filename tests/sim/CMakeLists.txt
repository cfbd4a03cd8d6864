# tests/sim: the MuJoCo HAL backend through the HAL interface.
# The wall-clock test runs 20 s of real time (HRP2_SIM_WALL_SECONDS=60 for
# the full minute); the lockstep tests run on the simulated clock.
hrp2_add_gtest(sim_backend_test
  SOURCES sim_backend_test.cpp ${HRP2_ALLOC_INTERPOSER}
  LIBS hrp2_sim_backend
  LABEL sim TIMEOUT 300)

# hrp2-rt --hal=sim holding half-sitting for 60 s, lockstep and wall clock
# (the wall run takes a real minute).
if(TARGET hrp2-rt)
  foreach(clock lockstep wall)
    add_test(NAME sim_hrp2_rt_${clock}_60s
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hrp2_rt_sim_test.sh $<TARGET_FILE:hrp2-rt> ${clock} 60)
    set_tests_properties(sim_hrp2_rt_${clock}_60s PROPERTIES LABELS sim TIMEOUT 240)
  endforeach()
endif()

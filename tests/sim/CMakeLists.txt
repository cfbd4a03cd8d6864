# tests/sim: the MuJoCo HAL backend through the HAL interface.
# The wall-clock test runs 20 s of real time (HRP2_SIM_WALL_SECONDS=60 for
# the full minute); the lockstep tests run on the simulated clock.
hrp2_add_gtest(sim_backend_test
  SOURCES sim_backend_test.cpp ${HRP2_ALLOC_INTERPOSER}
  LIBS hrp2_sim_backend
  LABEL sim TIMEOUT 300)

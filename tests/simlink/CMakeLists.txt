# tests/simlink: the shared-memory link between hrp2-rt (--hal=shm) and a
# simulated robot in another process, against a fake server (a thread of the
# test, or a forked child). No MuJoCo: it runs in the cross build too.
hrp2_add_gtest(shm_backend_test
  SOURCES shm_backend_test.cpp ${HRP2_ALLOC_INTERPOSER}
  LIBS hrp2_simlink
  LABEL runtime)

# tests/solver: the solver's correctness tests (label solver) and, when
# HRP2_BENCH, its Google Benchmark. Costs per test are in each file's header.
hrp2_add_gtest(solver_core_test
  SOURCES box_qp_test.cpp lq_test.cpp
  LIBS hrp2_solver hrp2_cost Eigen3::Eigen
  LABEL solver)

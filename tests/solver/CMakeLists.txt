# tests/solver: the solver's correctness tests (label solver) and, when
# HRP2_BENCH, its Google Benchmark. Costs per test are in each file's header.
include(${PROJECT_SOURCE_DIR}/offboard/solver/SolverArch.cmake)
hrp2_add_gtest(solver_core_test
  SOURCES box_qp_test.cpp lq_test.cpp
  LIBS hrp2_solver hrp2_cost Eigen3::Eigen
  LABEL solver)
hrp2_add_gtest(solver_terms_test
  SOURCES terms_fd_test.cpp
  LIBS hrp2_solver hrp2_cost hrp2_policy
  LABEL solver)
hrp2_add_gtest(solver_toy_test
  SOURCES ilqr_toy_test.cpp
  LIBS hrp2_solver hrp2_cost
  LABEL solver)
hrp2_add_gtest(solver_alloc_test
  SOURCES alloc_test.cpp ${HRP2_ALLOC_INTERPOSER}
  LIBS hrp2_solver hrp2_cost
  LABEL solver)
hrp2_add_gtest(task_test
  SOURCES task_test.cpp term_types_test.cpp schedule_test.cpp
  LIBS hrp2_task hrp2_solver hrp2_cost
  LABEL solver)

foreach(_t solver_core_test solver_terms_test solver_toy_test solver_alloc_test task_test)
  hrp2_solver_arch(${_t})
endforeach()
hrp2_add_gtest(hrp2_solver_test
  SOURCES hrp2_solver_test.cpp
  LIBS hrp2_task hrp2_solver hrp2_cost hrp2_policy
  LABEL solver
  TIMEOUT 300)
hrp2_solver_arch(hrp2_solver_test)
hrp2_add_gtest(solver_exact_step_test
  SOURCES exact_step_test.cpp derivative_accuracy.cpp
  LIBS hrp2_task hrp2_solver hrp2_cost
  LABEL solver)
hrp2_solver_arch(solver_exact_step_test)
hrp2_add_gtest(solver_step_plan_test
  SOURCES step_plan_test.cpp closed_loop_states.cpp
  LIBS hrp2_task hrp2_solver hrp2_cost
  LABEL solver
  TIMEOUT 300)
hrp2_solver_arch(solver_step_plan_test)

# The solver benchmark (make bench): ./solver_bench [--threads=1,2,16] ...
if(HRP2_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(solver_bench solver_bench.cpp closed_loop_states.cpp derivative_accuracy.cpp fd_step_cost.cpp)
  target_link_libraries(solver_bench PRIVATE hrp2_task hrp2_solver benchmark::benchmark)
  hrp2_target_defaults(solver_bench)
  hrp2_solver_arch(solver_bench)
endif()

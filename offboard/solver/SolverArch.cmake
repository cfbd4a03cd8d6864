# offboard/solver/SolverArch.cmake — the instruction set of the solver's code.
#
# The Riccati sweep and the cost derivatives are dense Eigen products. With
# AVX2/FMA (-march=x86-64-v3, any x86 since Haswell) the backward pass takes
# 2.9 ms of CPU per iteration instead of 5.6 ms (ndx 72, nu 26, N 25;
# measured on the 2-core VM). Every target that compiles Eigen code of the
# solver, cost, task and MPC libraries, their tests and hrp2-mpc gets the
# same flag: mixing flags across objects that share Eigen template
# instances would break the one-definition rule (no other folder uses Eigen
# in code linked with these). Not -march=native: GCC 12 warns
# (-Wmaybe-uninitialized, a false positive) inside its AVX-512 intrinsics
# through Eigen. Set HRP2_SOLVER_ARCH to "" for the compiler's default
# (x86-64, SSE2) or to another -march value.
include_guard(GLOBAL)
set(HRP2_SOLVER_ARCH "x86-64-v3" CACHE STRING "-march for the solver's targets (empty: compiler default)")
function(hrp2_solver_arch tgt)
  if(HRP2_SOLVER_ARCH)
    target_compile_options(${tgt} PRIVATE -march=${HRP2_SOLVER_ARCH})
  endif()
endfunction()

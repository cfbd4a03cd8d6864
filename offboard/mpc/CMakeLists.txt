# offboard/mpc: the MPC loop (hrp2_mpc), the links it runs over (the in-process
# robot-side runtime, DDS), hrp2-mpc.
include(${PROJECT_SOURCE_DIR}/offboard/solver/SolverArch.cmake)
add_library(hrp2_mpc
  policy_export.cpp
  state_predictor.cpp
  state_update.cpp
  mpc_loop.cpp
  cycle_log.cpp
  inprocess_robot.cpp
  solver_links.cpp
  scripted_targets.cpp
  status_publisher.cpp)
target_include_directories(hrp2_mpc PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hrp2_mpc PUBLIC hrp2_task hrp2_solver hrp2_policy hrp2_robot hrp2_sim_backend PRIVATE hrp2_csv)
hrp2_target_defaults(hrp2_mpc)
hrp2_solver_arch(hrp2_mpc)

add_executable(hrp2-mpc main.cpp)
target_link_libraries(hrp2-mpc PRIVATE hrp2_mpc CLI11::CLI11)
hrp2_target_defaults(hrp2-mpc)
# GCC 12 reports a false -Wnull-dereference inside libstdc++'s string move
# when CLI11's list options (CLI::detail::split) are inlined into main.
# main.cpp compiles no Eigen code (the libraries' headers keep it out), so
# it keeps the compiler's default -march.
target_compile_options(hrp2-mpc PRIVATE -Wno-null-dereference)
# --link=dds when this build has the DDS link (drivers/ is configured first).
if(TARGET hrp2_dds)
  target_link_libraries(hrp2_mpc PUBLIC hrp2_dds)
  target_compile_definitions(hrp2_mpc PRIVATE HRP2_HAVE_DDS=1)
endif()

# offboard/sysid/: actuator identification (hrp2-sysid), the paper's §III.
# Ceres (libceres-dev) solves the per-joint fits: bounds, a robust loss, the
# covariance of the identified gains.
find_package(Ceres REQUIRED)
add_library(hrp2_sysid
  sysid_log.cpp
  excitation.cpp
  record.cpp
  identify.cpp
  mass.cpp
  report.cpp)
target_include_directories(hrp2_sysid PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hrp2_sysid PUBLIC hrp2_model hrp2_hal hrp2_rtcore Threads::Threads PRIVATE Ceres::ceres hrp2_csv)
hrp2_target_defaults(hrp2_sysid)

# On the simulated robot: recording from a --hal spec, the judge (the
# plant's truth), the whole flow.
add_library(hrp2_sysid_sim
  record_spec.cpp
  judge.cpp
  flow.cpp)
target_include_directories(hrp2_sysid_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hrp2_sysid_sim PUBLIC hrp2_sysid hrp2_sim_backend)
hrp2_target_defaults(hrp2_sysid_sim)

add_executable(hrp2-sysid main.cpp)
target_link_libraries(hrp2-sysid PRIVATE hrp2_sysid_sim CLI11::CLI11)
hrp2_target_defaults(hrp2-sysid)

# drivers/sim/: the MuJoCo plant as a HAL backend (--hal=sim). Offboard only.
find_package(yaml-cpp REQUIRED)
add_library(hrp2_sim_backend
  sim_config.cpp
  plant.cpp
  ground_truth.cpp
  sim_backend.cpp)
target_include_directories(hrp2_sim_backend PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hrp2_sim_backend PUBLIC hrp2_model hrp2_hal hrp2_rtcore PRIVATE yaml-cpp)
hrp2_target_defaults(hrp2_sim_backend)

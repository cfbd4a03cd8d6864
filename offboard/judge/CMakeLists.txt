# offboard/judge: the verdict on a hardware-in-the-loop run from its logs
# (hrp2_judge; CSVs only, no MuJoCo): the paper's figures, outages, the
# switch discontinuity, the base estimate against the truth, the criteria.
add_library(hrp2_judge
  hil_metrics.cpp
  outage_metrics.cpp
  switch_jumps.cpp
  estimator_metrics.cpp
  verdict.cpp)
target_include_directories(hrp2_judge PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hrp2_judge PUBLIC hrp2_csv hrp2_rtcore PRIVATE hrp2_hal)
hrp2_target_defaults(hrp2_judge)

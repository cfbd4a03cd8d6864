# policy/: the policy type, validation, resampling, evaluation, file format.
add_library(hrp2_policy
  policy.cpp
  validate.cpp
  resample.cpp
  evaluate.cpp
  link.cpp
  policy_file.cpp
  wave_policy.cpp)
target_include_directories(hrp2_policy PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hrp2_policy PUBLIC hrp2_hal hrp2_rtcore)
hrp2_target_defaults(hrp2_policy)

add_executable(hrp2-policy app/hrp2_policy_main.cpp)
target_link_libraries(hrp2-policy PRIVATE hrp2_policy CLI11::CLI11)
hrp2_target_defaults(hrp2-policy)

# hrp2-hil-eval: judges a HIL run from its logs (offboard/judge; no MuJoCo needed).
add_executable(hrp2-hil-eval hil_eval_main.cpp)
target_include_directories(hrp2-hil-eval PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(hrp2-hil-eval PRIVATE hrp2_judge CLI11::CLI11)
hrp2_target_defaults(hrp2-hil-eval)

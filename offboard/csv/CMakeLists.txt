# offboard/csv/: hrp2_csv, the one reader of the project's CSV files (run
# logs, target schedules, identification logs). Depends only on rt/core's
# error values: no MuJoCo, so the judge (offboard/judge) links it as it is.
add_library(hrp2_csv csv_table.cpp)
target_include_directories(hrp2_csv PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hrp2_csv PUBLIC hrp2_rtcore)
hrp2_target_defaults(hrp2_csv)

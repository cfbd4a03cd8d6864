# tests/judge: the verdict on a run (offboard/judge).
hrp2_add_gtest(judge_test SOURCES estimator_metrics_test.cpp LIBS hrp2_judge LABEL judge)
target_include_directories(judge_test PRIVATE ${PROJECT_SOURCE_DIR})

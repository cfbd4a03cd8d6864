# tests/fuzz/: libFuzzer harnesses for every decoder that takes bytes from
# outside (README "Fuzzing"). Each harness is one LLVMFuzzerTestOneInput,
# built two ways:
#   - in every build tree, linked with replay_main.cpp: ctest `fuzz_replay_*`
#     runs it over its seed corpus (corpus/NAME) and the regression inputs
#     (regressions/NAME), so a fixed crash stays fixed in every build;
#   - in the fuzz tree (HRP2_FUZZ=ON: clang, ASan + UBSan, `make fuzz`),
#     linked with libFuzzer: ctest `fuzz_*` runs it over the same inputs and
#     then mutates for HRP2_FUZZ_CTEST_SECONDS; tests/fuzz/run_fuzz.sh runs
#     each for FUZZ_SECONDS and prints RESULT fuzz lines.
# The seed corpora are made by hrp2-fuzz-seeds (make_seeds.cpp) and committed.
set(HRP2_FUZZ_CTEST_SECONDS 5 CACHE STRING "libFuzzer seconds per harness in ctest (fuzz tree)")
set(_corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set(_regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions)

# hrp2_fuzz_harness(NAME SOURCES ... LIBS ... [DEFS ...])
function(hrp2_fuzz_harness name)
  cmake_parse_arguments(A "" "" "SOURCES;LIBS;DEFS" ${ARGN})
  set(tgt hrp2-fuzz-${name})
  if(HRP2_FUZZ)
    add_executable(${tgt} ${A_SOURCES})
    target_link_options(${tgt} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${tgt} ${A_SOURCES} replay_main.cpp)
  endif()
  target_link_libraries(${tgt} PRIVATE ${A_LIBS})
  target_include_directories(${tgt} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${tgt} PRIVATE ${A_DEFS})
  hrp2_target_defaults(${tgt})
  # Regression inputs (crashes once found, kept) where a folder holds some;
  # add the folder, then re-run cmake.
  set(_inputs ${_corpus}/${name})
  if(EXISTS ${_regressions}/${name})
    list(APPEND _inputs ${_regressions}/${name})
  endif()
  if(HRP2_FUZZ)
    # New inputs go into the build tree; the committed corpora are only read.
    set(_work ${CMAKE_CURRENT_BINARY_DIR}/work/${name})
    add_test(NAME fuzz_${name}
      COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
        bash -c "mkdir -p '${_work}' && exec '$<TARGET_FILE:${tgt}>' -max_total_time=${HRP2_FUZZ_CTEST_SECONDS} -timeout=20 -rss_limit_mb=4096 -print_final_stats=1 -artifact_prefix='${_work}/' '${_work}' ${_inputs}")
    set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz TIMEOUT 300)
  else()
    add_test(NAME fuzz_replay_${name} COMMAND ${tgt} ${_inputs})
    set_tests_properties(fuzz_replay_${name} PROPERTIES LABELS fuzz TIMEOUT 300)
  endif()
endfunction()

if(TARGET hrp2_dds)
  hrp2_fuzz_harness(dds_policy SOURCES fuzz_dds_policy.cpp LIBS hrp2_dds hrp2_policy)
  hrp2_fuzz_harness(dds_state SOURCES fuzz_dds_messages.cpp LIBS hrp2_dds DEFS HRP2_FUZZ_TOPIC=1)
  hrp2_fuzz_harness(dds_target SOURCES fuzz_dds_messages.cpp LIBS hrp2_dds DEFS HRP2_FUZZ_TOPIC=2)
  hrp2_fuzz_harness(dds_heartbeat SOURCES fuzz_dds_messages.cpp LIBS hrp2_dds DEFS HRP2_FUZZ_TOPIC=3)
endif()
hrp2_fuzz_harness(policy_file SOURCES fuzz_policy_file.cpp LIBS hrp2_policy)
hrp2_fuzz_harness(shm_region SOURCES fuzz_shm_region.cpp LIBS hrp2_simlink)
if(TARGET hrp2_can_vdrives)
  hrp2_fuzz_harness(can_master SOURCES fuzz_can_master.cpp LIBS hrp2_can hrp2_can_vdrives)
endif()

# The task parser: the offboard library where it is built, else (the fuzz
# tree, where MuJoCo is installed: make deps installs it) the parser with
# the shipped term types and the cost terms they build, without the solver
# (offboard/task/TaskSpec.cmake).
if(TARGET hrp2_task)
  hrp2_fuzz_harness(task_yaml SOURCES fuzz_task_yaml.cpp LIBS hrp2_task)
elseif(HRP2_FUZZ AND TARGET hrp2_model)
  include(${PROJECT_SOURCE_DIR}/offboard/task/TaskSpec.cmake)
  hrp2_fuzz_harness(task_yaml SOURCES fuzz_task_yaml.cpp LIBS hrp2_task_spec hrp2_policy)
endif()

# The spec parsers; --sim= where the simulator's settings parser is built
# (it names the MuJoCo scenes): the offboard library, or in the fuzz tree
# sim_config.cpp alone on the model library.
set(_spec_libs hrp2_runtime hrp2_simlink hrp2_hal)
set(_spec_defs HRP2_FUZZ_HAVE_SIM=0)
if(TARGET hrp2_sim_backend)
  list(APPEND _spec_libs hrp2_sim_backend)
  set(_spec_defs HRP2_FUZZ_HAVE_SIM=1)
elseif(TARGET hrp2_model)
  find_package(yaml-cpp REQUIRED)
  add_library(hrp2_fuzz_sim_config STATIC ${PROJECT_SOURCE_DIR}/drivers/sim/sim_config.cpp)
  target_include_directories(hrp2_fuzz_sim_config PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(hrp2_fuzz_sim_config PUBLIC hrp2_model hrp2_hal PRIVATE yaml-cpp)
  list(APPEND _spec_libs hrp2_fuzz_sim_config)
  set(_spec_defs HRP2_FUZZ_HAVE_SIM=1)
endif()
if(TARGET hrp2_can_backend AND TARGET hrp2_dds)
  hrp2_fuzz_harness(spec_args SOURCES fuzz_spec_args.cpp LIBS ${_spec_libs} hrp2_can_backend hrp2_dds DEFS ${_spec_defs})
endif()

# The seed generator (main trees only; its output is committed).
if(NOT HRP2_FUZZ AND TARGET hrp2_dds AND TARGET hrp2_can)
  add_executable(hrp2-fuzz-seeds make_seeds.cpp)
  target_link_libraries(hrp2-fuzz-seeds PRIVATE hrp2_dds hrp2_simlink hrp2_can hrp2_policy)
  target_include_directories(hrp2-fuzz-seeds PRIVATE ${PROJECT_SOURCE_DIR})
  hrp2_target_defaults(hrp2-fuzz-seeds)
endif()

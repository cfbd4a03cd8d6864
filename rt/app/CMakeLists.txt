# hrp2-rt: added last by the top-level CMakeLists so it can see which
# optional backends (sim, can) and links (dds) this build has.
add_executable(hrp2-rt hrp2_rt_main.cpp status_line.cpp builtins.cpp ${HRP2_ALLOC_INTERPOSER})
target_link_libraries(hrp2-rt PRIVATE hrp2_robot hrp2_simlink CLI11::CLI11)
hrp2_target_defaults(hrp2-rt)
foreach(_opt IN ITEMS "sim_backend;SIM" "can_backend;CAN" "dds;DDS")
  list(GET _opt 0 _lib)
  list(GET _opt 1 _def)
  if(TARGET hrp2_${_lib})
    target_link_libraries(hrp2-rt PRIVATE hrp2_${_lib})
    target_compile_definitions(hrp2-rt PRIVATE HRP2_HAVE_${_def}=1)
  endif()
endforeach()

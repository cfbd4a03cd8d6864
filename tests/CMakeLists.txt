# tests/: one folder per concern. Folders whose code needs MuJoCo are listed
# in HRP2_OFFBOARD_TEST_DIRS and skipped in the onboard (cross) build.
set(HRP2_OFFBOARD_TEST_DIRS sim model solver mpc sysid hil)
file(GLOB _subdirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _subdirs)
foreach(_d IN LISTS _subdirs)
  if(NOT IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${_d} OR NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_d}/CMakeLists.txt)
    continue()
  endif()
  if(NOT HRP2_OFFBOARD AND _d IN_LIST HRP2_OFFBOARD_TEST_DIRS)
    continue()
  endif()
  add_subdirectory(${_d})
endforeach()

# MuJoCo 2.2.2 from Debian (libmujoco-dev). Its exported target lists
# /usr/include/libqhull_r/ as an include directory; libqhull-dev provides it
# (make deps installs it). We drop the entry if it is missing anyway, so a
# machine without libqhull-dev still configures.
find_package(mujoco 2.2.2 REQUIRED)
get_target_property(_mj_inc mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
if(_mj_inc)
  set(_kept "")
  foreach(_d IN LISTS _mj_inc)
    if(EXISTS "${_d}")
      list(APPEND _kept "${_d}")
    endif()
  endforeach()
  set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_kept}")
endif()

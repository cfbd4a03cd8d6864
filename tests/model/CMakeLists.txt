# tests/model: the HRP-2 MJCF and hrp2_model.
hrp2_add_gtest(model_test SOURCES model_test.cpp LIBS hrp2_model LABEL model TIMEOUT 300)

# MuJoCo's own check (compile, save, reload, compare) on every scene.
# mujoco-testxml exits 0 even on a parse error, so its output is matched.
# It saves and reloads `_tempfile_.xml` in the directory of the model file
# it is given (not its working directory), then deletes it: run on the
# source tree, the three scenes (run in parallel) overwrite and delete each
# other's file (XML_ERROR_FILE_NOT_FOUND, 2 failures in 40 runs at -j3), and
# a killed run leaves it in the tree. So each scene is checked on a copy of
# the model's XML files of its own, in the build tree (configure_file:
# copied again whenever a source file changes).
find_program(MUJOCO_TESTXML mujoco-testxml)
if(MUJOCO_TESTXML)
  file(GLOB _model_xml RELATIVE ${HRP2_MODEL_DIR} CONFIGURE_DEPENDS ${HRP2_MODEL_DIR}/*.xml)
  foreach(scene flat table hanging)
    set(_dir ${CMAKE_CURRENT_BINARY_DIR}/testxml_${scene})
    foreach(_xml IN LISTS _model_xml)
      configure_file(${HRP2_MODEL_DIR}/${_xml} ${_dir}/${_xml} COPYONLY)
    endforeach()
    add_test(NAME model_testxml_${scene}
             COMMAND ${MUJOCO_TESTXML} ${_dir}/scene_${scene}.xml
             WORKING_DIRECTORY ${_dir})
    set_tests_properties(model_testxml_${scene} PROPERTIES
      LABELS model TIMEOUT 60
      PASS_REGULAR_EXPRESSION "Comparison of original and saved model"
      FAIL_REGULAR_EXPRESSION "[Ee]rror")
  endforeach()
else()
  message(WARNING "mujoco-testxml not found (Debian package libmujoco-samples): model_testxml tests skipped")
endif()

# The onboard kinematics (hal/kinematics.h) against MuJoCo's.
hrp2_add_gtest(kinematics_test SOURCES kinematics_test.cpp LIBS hrp2_model hrp2_hal Eigen3::Eigen LABEL model)

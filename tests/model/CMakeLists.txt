# tests/model: the HRP-2 MJCF and hrp2_model.
hrp2_add_gtest(model_test SOURCES model_test.cpp LIBS hrp2_model LABEL model TIMEOUT 300)

# MuJoCo's own check (compile, save, reload, compare) on every scene.
# mujoco-testxml exits 0 even on a parse error, so its output is matched.
# It saves and reloads `_tempfile_.xml` in its working directory: each scene
# gets a directory of its own, or the three (run in parallel) overwrite each
# other's file (XML_ERROR_FILE_NOT_FOUND on a fresh machine).
find_program(MUJOCO_TESTXML mujoco-testxml)
if(MUJOCO_TESTXML)
  foreach(scene flat table hanging)
    set(_dir ${CMAKE_CURRENT_BINARY_DIR}/testxml_${scene})
    file(MAKE_DIRECTORY ${_dir})
    add_test(NAME model_testxml_${scene}
             COMMAND ${MUJOCO_TESTXML} ${HRP2_MODEL_DIR}/scene_${scene}.xml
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

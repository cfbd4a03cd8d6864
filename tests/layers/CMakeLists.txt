# tests/layers: the layer order of README.md ("Repository") on every
# project #include (label layers; reads the source tree, no build needed).
hrp2_add_gtest(layers_test
  SOURCES layers_test.cpp layer_check.cpp
  LABEL layers)
target_include_directories(layers_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(layers_test PRIVATE HRP2_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

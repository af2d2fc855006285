# beginShape()/line()/point() pixel tests: the scene sketch, run headless per case, against
# hand-computed P3D values (see test_shape_pixels.cpp).
set(P3D_SHAPE_SKETCH_DIR ${CMAKE_CURRENT_BINARY_DIR}/shape-sketch)
add_executable(p3d_shape_scene shape_scene.cpp)
target_link_libraries(p3d_shape_scene PRIVATE p3d)
target_compile_options(p3d_shape_scene PRIVATE ${P3D_WARNINGS})
set_target_properties(p3d_shape_scene PROPERTIES OUTPUT_NAME shape_scene
                      RUNTIME_OUTPUT_DIRECTORY ${P3D_SHAPE_SKETCH_DIR})

add_executable(test_shape_pixels test_shape_pixels.cpp)
target_include_directories(test_shape_pixels PRIVATE ${CMAKE_SOURCE_DIR}/runtime)
target_link_libraries(test_shape_pixels PRIVATE p3d_core GTest::gtest_main)
target_compile_options(test_shape_pixels PRIVATE ${P3D_WARNINGS})
target_compile_definitions(test_shape_pixels PRIVATE P3D_SHAPE_SCENE="$<TARGET_FILE:p3d_shape_scene>")
add_dependencies(test_shape_pixels p3d_shape_scene)
# Every test name starts with "shapes." so that `ctest -R shapes` selects them.
gtest_discover_tests(test_shape_pixels TEST_PREFIX "shapes." DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS pixels TIMEOUT 60)

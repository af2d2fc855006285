# Issue 18's API drawn headless: 2D primitives, colour modes, depth hints, pixels[], 2D sketches
# and a literal port that reads mousePressed as a variable (test_api_pixels.cpp), against values
# derived by hand from Processing's definitions. One scene executable draws every case, one a
# frame (api_cases.h), so the whole file costs one headless start-up.
set(P3D_API_SKETCH_DIR ${CMAKE_CURRENT_BINARY_DIR}/api-sketches)
add_executable(p3d_api_scene api_scene.cpp)
target_link_libraries(p3d_api_scene PRIVATE p3d)
target_compile_options(p3d_api_scene PRIVATE ${P3D_WARNINGS})
set_target_properties(p3d_api_scene PROPERTIES OUTPUT_NAME api_scene RUNTIME_OUTPUT_DIRECTORY ${P3D_API_SKETCH_DIR})

add_executable(test_api_pixels test_api_pixels.cpp)
target_include_directories(test_api_pixels PRIVATE ${CMAKE_SOURCE_DIR}/runtime)
target_link_libraries(test_api_pixels PRIVATE p3d_core GTest::gtest_main)
target_compile_options(test_api_pixels PRIVATE ${P3D_WARNINGS})
target_compile_definitions(test_api_pixels PRIVATE P3D_API_SCENE="$<TARGET_FILE:p3d_api_scene>")
add_dependencies(test_api_pixels p3d_api_scene)
# Every test name starts with "api." so that `ctest -R api` selects them.
gtest_discover_tests(test_api_pixels TEST_PREFIX "api." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS pixels TIMEOUT 60)

# A 2D sketch (size(w, h)) and the same source as P3D: the same pixels.
foreach(variant 2d p3d)
  add_executable(p3d_api_sketch_${variant} sketch_2d.cpp)
  target_link_libraries(p3d_api_sketch_${variant} PRIVATE p3d)
  target_compile_options(p3d_api_sketch_${variant} PRIVATE ${P3D_WARNINGS})
  set_target_properties(p3d_api_sketch_${variant} PROPERTIES OUTPUT_NAME sketch_${variant}
                        RUNTIME_OUTPUT_DIRECTORY ${P3D_API_SKETCH_DIR})
  add_dependencies(test_api_pixels p3d_api_sketch_${variant})
endforeach()
target_compile_definitions(p3d_api_sketch_p3d PRIVATE AS_P3D=1)
target_compile_definitions(test_api_pixels PRIVATE P3D_API_SKETCH_2D="$<TARGET_FILE:p3d_api_sketch_2d>"
                           P3D_API_SKETCH_P3D="$<TARGET_FILE:p3d_api_sketch_p3d>"
                           P3D_PRESS_TO_LIGHT="$<TARGET_FILE:press_to_light>")
add_dependencies(test_api_pixels press_to_light)

# Java's callback and variable spellings compile (or fail saying what to write).
add_test(NAME api.compile COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_compile.sh ${CMAKE_CXX_COMPILER}
                                  ${CMAKE_SOURCE_DIR}/runtime/include)
set_tests_properties(api.compile PROPERTIES TIMEOUT 120)

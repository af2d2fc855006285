# text(): layout and API unit tests (no GL; FreeType read directly for the expected values),
# and headless tests of text pixels and of the materialProperties sketch (exercise 13.1).
add_executable(test_text_layout test_text_layout.cpp ${CMAKE_SOURCE_DIR}/tests/unit/sketch_stubs.cpp)
target_include_directories(test_text_layout PRIVATE ${CMAKE_SOURCE_DIR}/runtime)
target_link_libraries(test_text_layout PRIVATE p3d_core Freetype::Freetype GTest::gtest_main)
target_compile_options(test_text_layout PRIVATE ${P3D_WARNINGS})
gtest_discover_tests(test_text_layout TEST_PREFIX "text." DISCOVERY_TIMEOUT 30)

# The probe sketch, kept out of bin/ (it is not a chapter sketch).
set(P3D_TEXT_PROBE_DIR ${CMAKE_CURRENT_BINARY_DIR}/probe)
add_executable(p3d_text_probe text_probe.cpp)
target_link_libraries(p3d_text_probe PRIVATE p3d)
target_compile_options(p3d_text_probe PRIVATE ${P3D_WARNINGS})
set_target_properties(p3d_text_probe PROPERTIES OUTPUT_NAME text_probe RUNTIME_OUTPUT_DIRECTORY ${P3D_TEXT_PROBE_DIR})

add_executable(test_text_sketches test_text_sketches.cpp)
target_include_directories(test_text_sketches PRIVATE ${CMAKE_SOURCE_DIR}/runtime)
target_link_libraries(test_text_sketches PRIVATE p3d_pixel_harness p3d_core Freetype::Freetype GTest::gtest_main)
target_compile_options(test_text_sketches PRIVATE ${P3D_WARNINGS})
target_compile_definitions(test_text_sketches PRIVATE P3D_TEXT_PROBE="$<TARGET_FILE:p3d_text_probe>"
                           P3D_MATERIAL_SKETCH="$<TARGET_FILE:materialProperties>")
add_dependencies(test_text_sketches p3d_text_probe materialProperties)
gtest_discover_tests(test_text_sketches TEST_PREFIX "text." DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS pixels TIMEOUT 120)

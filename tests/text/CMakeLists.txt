# text(): layout and API unit tests (no GL; FreeType read directly for the expected values),
# and headless tests of text pixels and of the materialProperties sketch (exercise 13.1).
add_executable(test_text_layout test_text_layout.cpp ${CMAKE_SOURCE_DIR}/tests/unit/sketch_stubs.cpp)
target_include_directories(test_text_layout PRIVATE ${CMAKE_SOURCE_DIR}/runtime)
target_link_libraries(test_text_layout PRIVATE p3d_core Freetype::Freetype GTest::gtest_main)
target_compile_options(test_text_layout PRIVATE ${P3D_WARNINGS})
gtest_discover_tests(test_text_layout TEST_PREFIX "text." DISCOVERY_TIMEOUT 30)

# The committed screenshots still match what their programs render (docs/screenshots.list).
add_test(NAME screenshots COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_screenshots.sh
                                  ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${PROJECT_SOURCE_DIR})
set_tests_properties(screenshots PROPERTIES TIMEOUT 300)

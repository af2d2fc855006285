# The committed screenshots still match what their programs render (docs/screenshots.list).
add_test(NAME screenshots COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_screenshots.sh
                                  ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${PROJECT_SOURCE_DIR})
set_tests_properties(screenshots PROPERTIES TIMEOUT 300)
# docs/architecture.md: every path it names exists, its functions are where it says, and the
# runtime's folders include only what its table allows.
add_test(NAME architecture COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_architecture.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(architecture PROPERTIES TIMEOUT 60)

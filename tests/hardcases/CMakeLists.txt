# Bad-input scenes rendered headless: exit code, the documented fallback picture, one
# message per cause, and no NaN (the object is still there where it should be drawn).
add_executable(hard_scene hard_scene.cpp)
target_link_libraries(hard_scene PRIVATE p3d)
add_test(NAME hardcases COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_hardcases.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(hardcases PROPERTIES TIMEOUT 400)

# The failure paths (docs/failures.md: one check per line of its table): hard_failures is the
# sketch, test_failures.sh the checks.
add_executable(hard_failures hard_failures.cpp)
target_link_libraries(hard_failures PRIVATE p3d)
add_test(NAME hardcases_failures COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_failures.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(hardcases_failures PROPERTIES TIMEOUT 300)

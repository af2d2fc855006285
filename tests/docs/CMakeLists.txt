# The committed screenshots still match what their programs render (docs/screenshots.list).
add_test(NAME screenshots COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_screenshots.sh
                                  ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${PROJECT_SOURCE_DIR})
set_tests_properties(screenshots PROPERTIES TIMEOUT 300)

# The pages stay true (test_docs: their commands, links, anchors, the README's size, the
# Japanese pages against the English ones, links to Processing's reference, no citations of
# files outside the repository) and the exercises' answers too (test_exercises).
add_executable(test_docs test_docs.cpp test_exercises.cpp markdown.cpp)
target_include_directories(test_docs PRIVATE ${CMAKE_SOURCE_DIR}/runtime)
target_link_libraries(test_docs PRIVATE p3d_core glm::glm GTest::gtest_main)
target_compile_options(test_docs PRIVATE ${P3D_WARNINGS})
target_compile_definitions(test_docs PRIVATE P3D_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           P3D_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
# The programs the pages run: the calculator, every sketch and every example.
add_dependencies(test_docs brdf)
file(GLOB p3d_docs_programs LIST_DIRECTORIES true CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/sketches/* ${PROJECT_SOURCE_DIR}/examples/*)
foreach(p ${p3d_docs_programs})
  get_filename_component(name ${p} NAME_WE)
  if(TARGET ${name})
    add_dependencies(test_docs ${name})
  endif()
endforeach()
gtest_discover_tests(test_docs TEST_PREFIX "docs." NO_PRETTY_VALUES DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120)
# docs/architecture.md: every path it names exists, its functions are where it says, and the
# runtime's folders include only what its table allows.
add_test(NAME architecture COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_architecture.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(architecture PROPERTIES TIMEOUT 60)

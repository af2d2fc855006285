# The chapter's specular reflection models: the reference runtime/shading/brdf.h in float and double,
# the shared float source the renderers run (runtime/shading/lighting.h) against it, and the
# `brdf` calculator (runtime/tools/brdf.cpp). No GL, no window. ctest -R brdf runs them all.
add_executable(test_brdf test_values.cpp test_properties.cpp test_cli.cpp test_shared.cpp)
target_include_directories(test_brdf PRIVATE ${CMAKE_SOURCE_DIR}/runtime ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_brdf PRIVATE glm::glm GTest::gtest_main)
target_compile_options(test_brdf PRIVATE ${P3D_WARNINGS})
# The CLI tests run build/bin/brdf.
target_compile_definitions(test_brdf PRIVATE P3D_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(test_brdf brdf)
gtest_discover_tests(test_brdf TEST_PREFIX "brdf." DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 60)

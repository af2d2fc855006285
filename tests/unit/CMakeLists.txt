# Unit tests: no GL, no window. The API runs against a recording renderer.
add_executable(test_unit test_state.cpp test_mesh.cpp test_input.cpp test_shapes.cpp test_live.cpp test_options.cpp
                         test_java_reference.cpp test_api_state.cpp test_cpu_renderer.cpp
                         test_failures.cpp ${CMAKE_SOURCE_DIR}/runtime/main/options.cpp
                         ${CMAKE_SOURCE_DIR}/runtime/main/guard.cpp ${CMAKE_SOURCE_DIR}/runtime/main/process_setup.cpp)
target_include_directories(test_unit PRIVATE ${CMAKE_SOURCE_DIR}/runtime)
target_link_libraries(test_unit PRIVATE p3d_cpu p3d_core GTest::gtest_main Threads::Threads)
# The API declares the sketch callbacks; the unit tests are not a sketch, so give them bodies.
target_sources(test_unit PRIVATE sketch_stubs.cpp)
gtest_discover_tests(test_unit DISCOVERY_TIMEOUT 30)

# speed-vs-error (runtime/tools): the ray-cast reference on its own and sphereDetailAuto()'s
# rules (test_raycast, no GL), and the tool's --quick sweep: the CSV contract, agreement with
# GL at high detail under Phong shading, the convergence orders (test_sweep, headless GL).
add_executable(test_raycast test_raycast.cpp ${CMAKE_SOURCE_DIR}/tests/pixels/chapter_scenes.cpp
               ${CMAKE_SOURCE_DIR}/runtime/tools/sve_scenes.cpp ${CMAKE_SOURCE_DIR}/tests/unit/sketch_stubs.cpp)
target_include_directories(test_raycast PRIVATE ${CMAKE_SOURCE_DIR}/runtime ${CMAKE_SOURCE_DIR}/tests/unit
                           ${CMAKE_SOURCE_DIR}/tests/pixels)
target_link_libraries(test_raycast PRIVATE p3d_raycast p3d_reference p3d_core GTest::gtest_main)
target_compile_options(test_raycast PRIVATE ${P3D_WARNINGS})
gtest_discover_tests(test_raycast TEST_PREFIX "sve." DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 60)

add_executable(test_sve_sweep test_sweep.cpp)
target_link_libraries(test_sve_sweep PRIVATE GTest::gtest_main)
target_compile_options(test_sve_sweep PRIVATE ${P3D_WARNINGS})
target_compile_definitions(test_sve_sweep PRIVATE P3D_SPEED_VS_ERROR="$<TARGET_FILE:speed_vs_error>")
add_dependencies(test_sve_sweep speed_vs_error)
# One CTest test for the whole program: its cases share one --quick sweep (about 20 s), which
# per-case discovery would run once per case.
add_test(NAME sve.sweep COMMAND test_sve_sweep)
set_tests_properties(sve.sweep PROPERTIES TIMEOUT 300)

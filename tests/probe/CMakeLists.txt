# The pixel probe against the pictures it explains (test_probe.cpp): renderer_scenes' 87
# scenes, the chapter's sketches and every example.
add_executable(test_probe test_probe.cpp)
target_include_directories(test_probe PRIVATE ${CMAKE_SOURCE_DIR}/runtime)
target_link_libraries(test_probe PRIVATE p3d_core GTest::gtest_main)
target_compile_options(test_probe PRIVATE ${P3D_WARNINGS})
target_compile_definitions(test_probe PRIVATE P3D_RENDERER_SCENES="$<TARGET_FILE:p3d_renderer_scenes>"
                           P3D_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(test_probe p3d_renderer_scenes ${P3D_CHAPTER_SKETCHES} materialProperties all_models
                 fig13_01_shading_vs_shadowing fig13_02_04_reflection_vectors fig13_03_phong fig13_04_blinn
                 fig13_05_cook_torrance_metals fig13_06_constant_vs_smooth fig13_07_08_gouraud_quad
                 fig13_09_gouraud_vs_phong api_tour)
gtest_discover_tests(test_probe TEST_PREFIX "probe." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS probe TIMEOUT 300)

# F1 in a real window (Xvfb): the overlay shows and hides; no sketch or --record sees F1.
find_program(P3D_PROBE_XVFB_RUN xvfb-run)
add_test(NAME probe.window_f1 COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_probe_window.sh $<TARGET_FILE_DIR:input_probe>)
set_tests_properties(probe.window_f1 PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS window RESOURCE_LOCK p3d_window)

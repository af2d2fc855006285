# The CPU renderer against the GL renderer on llvmpipe (test_renderers.cpp): one test sketch
# drawing 87 sphere scenes (kept out of bin/), and the sketches, examples and benchmark scenes.
set(P3D_RENDERER_SCENES_DIR ${CMAKE_CURRENT_BINARY_DIR}/scenes)
add_executable(p3d_renderer_scenes renderer_scenes.cpp)
target_link_libraries(p3d_renderer_scenes PRIVATE p3d)
target_compile_options(p3d_renderer_scenes PRIVATE ${P3D_WARNINGS})
set_target_properties(p3d_renderer_scenes PROPERTIES OUTPUT_NAME renderer_scenes
                      RUNTIME_OUTPUT_DIRECTORY ${P3D_RENDERER_SCENES_DIR})

add_executable(test_renderers test_renderers.cpp)
target_include_directories(test_renderers PRIVATE ${CMAKE_SOURCE_DIR}/runtime)
target_link_libraries(test_renderers PRIVATE p3d_core GTest::gtest_main)
target_compile_options(test_renderers PRIVATE ${P3D_WARNINGS})
target_compile_definitions(test_renderers PRIVATE P3D_RENDERER_SCENES="$<TARGET_FILE:p3d_renderer_scenes>"
                           P3D_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(test_renderers p3d_renderer_scenes ${P3D_CHAPTER_SKETCHES} materialProperties all_models
                 fig13_01_shading_vs_shadowing fig13_02_04_reflection_vectors fig13_03_phong fig13_04_blinn
                 fig13_05_cook_torrance_metals fig13_06_constant_vs_smooth fig13_07_08_gouraud_quad
                 fig13_09_gouraud_vs_phong mixture_grid toroid rotate_push_pop space_junk)
gtest_discover_tests(test_renderers TEST_PREFIX "renderers." DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS renderers TIMEOUT 600)

# The sphere ray caster (runtime/render/sphere_raycast.cpp) against the mesh path: one test
# sketch rendering many scenes (kept out of bin/) and the chapter sketches, both ways.
set(P3D_RAYCAST_DIR ${CMAKE_CURRENT_BINARY_DIR}/scenes)
add_executable(p3d_raycast_scenes raycast_scenes.cpp)
target_link_libraries(p3d_raycast_scenes PRIVATE p3d)
target_compile_options(p3d_raycast_scenes PRIVATE ${P3D_WARNINGS})
set_target_properties(p3d_raycast_scenes PROPERTIES OUTPUT_NAME raycast_scenes RUNTIME_OUTPUT_DIRECTORY ${P3D_RAYCAST_DIR})

add_executable(p3d_cpu_frames cpu_frames.cpp)
target_link_libraries(p3d_cpu_frames PRIVATE p3d)
target_compile_options(p3d_cpu_frames PRIVATE ${P3D_WARNINGS})
set_target_properties(p3d_cpu_frames PROPERTIES OUTPUT_NAME cpu_frames RUNTIME_OUTPUT_DIRECTORY ${P3D_RAYCAST_DIR})

add_executable(test_raycast test_raycast.cpp)
target_include_directories(test_raycast PRIVATE ${CMAKE_SOURCE_DIR}/runtime)
target_link_libraries(test_raycast PRIVATE p3d_core GTest::gtest_main)
target_compile_options(test_raycast PRIVATE ${P3D_WARNINGS})
target_compile_definitions(test_raycast PRIVATE P3D_RAYCAST_SCENES="$<TARGET_FILE:p3d_raycast_scenes>"
                           P3D_CPU_FRAMES="$<TARGET_FILE:p3d_cpu_frames>"
                           P3D_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
                           P3D_SINGLE_SAMPLE_DIR="${CMAKE_BINARY_DIR}/tests/pixels/single-sample")
add_dependencies(test_raycast p3d_raycast_scenes p3d_cpu_frames ${P3D_CHAPTER_SKETCHES})
foreach(sketch ${P3D_CHAPTER_SKETCHES})
  add_dependencies(test_raycast p3d_pixels_${sketch}_1x)  # tests/pixels: single-sampled builds
endforeach()
# Disabled on branch `gl` (issue 17 item 6): the ray caster, the CPU frames and P3D_FAST are
# gone, so what these tests compare (P3D_FAST=1 / =cpu against =0) no longer exists; with
# P3D_FAST ignored both sides are the GL mesh path. The `cpu` engineer reworks them into the
# CPU renderer against GL over the same 87 scenes (raycast_scenes above stays built for that).
# gtest_discover_tests(test_raycast TEST_PREFIX "raycast." DISCOVERY_TIMEOUT 60
#                      PROPERTIES LABELS raycast TIMEOUT 300)

# The benchmark scenes (scenes/*.cpp, each with its Processing Java twin scenes/*.pde for
# processing.js): each becomes build/bin/<name>, like a sketch.
p3d_add_sketches(${CMAKE_CURRENT_SOURCE_DIR}/scenes)
# Benchmarks: they print tables and assert nothing (never a timed test).
add_executable(bench_sketches bench_sketches.cpp)
add_dependencies(bench_sketches ${P3D_CHAPTER_SKETCHES} all_models fig13_05_cook_torrance_metals)
add_custom_target(bench COMMAND bench_sketches DEPENDS bench_sketches ${P3D_CHAPTER_SKETCHES} USES_TERMINAL)
# The CPU renderer against GL (README "Speed"): bench_fast.
add_executable(bench_fast bench_fast.cpp)
add_dependencies(bench_fast ${P3D_CHAPTER_SKETCHES} bench_floor)
# What the headless platform costs by itself (README "Speed"): bench_platform (OSMesa's
# header only; the library is opened at run time, as the runtime opens it).
if(OSMESA_FOUND)
  add_executable(bench_platform bench_platform.cpp)
  target_include_directories(bench_platform PRIVATE ${OSMESA_INCLUDE_DIRS})
  target_link_libraries(bench_platform PRIVATE glad ${CMAKE_DL_LIBS})
endif()
# endShape()'s ear clipping of large concave polygons (core/ear_clip.h): bench_tessellate.
add_executable(bench_tessellate bench_tessellate.cpp)
target_include_directories(bench_tessellate PRIVATE ${CMAKE_SOURCE_DIR}/runtime)
target_link_libraries(bench_tessellate PRIVATE p3d_core)
# The bench scenes (tests/bench/scenes/<name>.pde and .cpp) here and in processing.js in
# headless Chromium, in one run (vs_processing_js.sh installs both on demand, outside the tree).
add_custom_target(bench_vs_pjs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/vs_processing_js.sh
                                       --bin ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} USES_TERMINAL)
file(GLOB P3D_BENCH_SCENES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenes/*.pde)
foreach(pde ${P3D_BENCH_SCENES})
  get_filename_component(scene ${pde} NAME_WE)
  if(TARGET ${scene})
    add_dependencies(bench_vs_pjs ${scene})
  endif()
endforeach()
# Every sketch and example headless (the default renderer) beside --renderer gl, and the
# chapter sketches beside another build (sketches_vs_gl.sh --baseline DIR): a table, no asserts.
add_custom_target(bench_sketches_vs_gl COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sketches_vs_gl.sh
                                               --bin ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} USES_TERMINAL)

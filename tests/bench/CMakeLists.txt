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

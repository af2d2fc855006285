# Command-line tools built on the runtime's headers (no GL, no window).
#   brdf: the student's calculator for the chapter's specular reflection models
#         (runtime/shading/brdf.h); `build/bin/brdf --help` lists its commands.
add_executable(brdf brdf.cpp)
target_include_directories(brdf PRIVATE ${CMAKE_SOURCE_DIR}/runtime)
target_link_libraries(brdf PRIVATE glm::glm)
target_compile_options(brdf PRIVATE ${P3D_WARNINGS})

# The ray-cast reference (true spheres, double precision, brdf.h): the error reference of
# speed-vs-error, linked by its tests too (tests/sve).
add_library(p3d_raycast STATIC raycast_reference.cpp)
target_include_directories(p3d_raycast PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${CMAKE_SOURCE_DIR}/runtime)
target_link_libraries(p3d_raycast PUBLIC glm::glm)
target_compile_options(p3d_raycast PRIVATE ${P3D_WARNINGS})

#   speed-vs-error: the sweep of docs/speed-vs-error.md (one headless GL context in-process).
add_executable(speed_vs_error speed_vs_error.cpp sve_scenes.cpp sve_report.cpp)
target_include_directories(speed_vs_error PRIVATE ${CMAKE_SOURCE_DIR}/runtime)
target_link_libraries(speed_vs_error PRIVATE p3d_gl p3d_core p3d_raycast)
target_compile_options(speed_vs_error PRIVATE ${P3D_WARNINGS})
set_target_properties(speed_vs_error PROPERTIES OUTPUT_NAME speed-vs-error)

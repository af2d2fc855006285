# Command-line tools built on the runtime's headers (no GL, no window).
#   brdf: the student's calculator for the chapter's specular reflection models
#         (runtime/shading/brdf.h); `build/bin/brdf --help` lists its commands.
add_executable(brdf brdf.cpp)
target_include_directories(brdf PRIVATE ${CMAKE_SOURCE_DIR}/runtime)
target_link_libraries(brdf PRIVATE glm::glm)
target_compile_options(brdf PRIVATE ${P3D_WARNINGS})

# Tests: unit tests (gtest, no GL), pixel tests against an independent double-precision
# reference, command-line tests, and real-window tests under Xvfb. Every test executable
# lands in build/bin/ too.
find_package(GTest REQUIRED)
include(GoogleTest)

# Small sketches that exist only to be driven by tests (e.g. an input logger).
p3d_add_sketches(${CMAKE_CURRENT_SOURCE_DIR}/sketches)

# The chapter sketches the end-to-end tests run.
set(P3D_CHAPTER_SKETCHES ambient specular shininess emissive)

add_subdirectory(unit)
add_subdirectory(brdf)
add_subdirectory(cli)
add_subdirectory(hardcases)
add_subdirectory(pixels)
add_subdirectory(shapes)
add_subdirectory(window)
add_subdirectory(docs)
add_subdirectory(bench)
add_subdirectory(renderers)
add_subdirectory(probe)
add_subdirectory(fuzz)
add_subdirectory(text)
add_subdirectory(sve)
add_subdirectory(shading)
add_subdirectory(api)
add_subdirectory(pde)

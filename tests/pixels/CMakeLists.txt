# Pixel tests: the chapter sketches, run headless, against the independent double-precision
# CPU reference in tests/reference (written from the P3D spec; it uses nothing from runtime/
# except p3d::readPng / writePng to load and save PNGs, and the header-only formulas of
# runtime/shading/brdf.h, which the chapter's specular models call: the GLSL is checked
# against that C++ source of truth).
add_library(p3d_reference STATIC ${CMAKE_SOURCE_DIR}/tests/reference/p3d_reference.cpp)
target_include_directories(p3d_reference PUBLIC ${CMAKE_SOURCE_DIR}/tests/reference
                           PRIVATE ${CMAKE_SOURCE_DIR}/runtime)
target_link_libraries(p3d_reference PRIVATE glm::glm)
target_compile_options(p3d_reference PRIVATE ${P3D_WARNINGS})

# The same chapter sketches built single-sampled (see single_sample_sketch.cpp), into their
# own folder so that bin/ keeps only the real sketches.
set(P3D_SINGLE_SAMPLE_DIR ${CMAKE_CURRENT_BINARY_DIR}/single-sample)
set(P3D_SINGLE_SAMPLE_TARGETS)
foreach(sketch ${P3D_CHAPTER_SKETCHES})
  set(target p3d_pixels_${sketch}_1x)
  add_executable(${target} single_sample_sketch.cpp)
  target_link_libraries(${target} PRIVATE p3d)
  target_compile_definitions(${target} PRIVATE
                             P3D_SKETCH_SOURCE="${CMAKE_SOURCE_DIR}/sketches/${sketch}.cpp")
  set_target_properties(${target} PROPERTIES OUTPUT_NAME ${sketch}
                        RUNTIME_OUTPUT_DIRECTORY ${P3D_SINGLE_SAMPLE_DIR})
  list(APPEND P3D_SINGLE_SAMPLE_TARGETS ${target})
endforeach()

# What both pixel test programs share: the temporary directory, running a sketch headless,
# the diagnostics (pixel_harness.h).
add_library(p3d_pixel_harness STATIC pixel_harness.cpp)
# runtime/ for "core/png_io.h" (p3d_core keeps that directory private).
target_include_directories(p3d_pixel_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           ${CMAKE_SOURCE_DIR}/runtime)
target_link_libraries(p3d_pixel_harness PUBLIC p3d_reference p3d_core GTest::gtest)
target_compile_options(p3d_pixel_harness PRIVATE ${P3D_WARNINGS})

add_executable(test_pixels test_sketch_pixels.cpp chapter_scenes.cpp)
# runtime/ for "core/png_io.h" (p3d_core keeps that directory private).
target_include_directories(test_pixels PRIVATE ${CMAKE_SOURCE_DIR}/runtime)
target_link_libraries(test_pixels PRIVATE p3d_pixel_harness p3d_reference p3d_core GTest::gtest_main)
target_compile_options(test_pixels PRIVATE ${P3D_WARNINGS})
target_compile_definitions(test_pixels PRIVATE P3D_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
                           P3D_SINGLE_SAMPLE_DIR="${P3D_SINGLE_SAMPLE_DIR}")
add_dependencies(test_pixels ${P3D_CHAPTER_SKETCHES} ${P3D_SINGLE_SAMPLE_TARGETS})

include(GoogleTest)
# Every test name starts with "pixels." so that `ctest -R pixel` selects them.
gtest_discover_tests(test_pixels TEST_PREFIX "pixels." DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS pixels TIMEOUT 60)

# The chapter's specular models x shading methods (test_model_pixels.cpp): one test sketch,
# single-sampled, driven by keys; kept out of bin/ (it is not a chapter sketch).
set(P3D_MODEL_SKETCH_DIR ${CMAKE_CURRENT_BINARY_DIR}/model-sketch)
add_executable(p3d_pixels_model_sketch model_sketch.cpp)
target_link_libraries(p3d_pixels_model_sketch PRIVATE p3d)
target_compile_options(p3d_pixels_model_sketch PRIVATE ${P3D_WARNINGS})
set_target_properties(p3d_pixels_model_sketch PROPERTIES OUTPUT_NAME model_sketch
                      RUNTIME_OUTPUT_DIRECTORY ${P3D_MODEL_SKETCH_DIR})

add_executable(test_model_pixels test_model_pixels.cpp)
# runtime/ for "core/png_io.h" and "shading/brdf.h", "shading/metals.h".
target_include_directories(test_model_pixels PRIVATE ${CMAKE_SOURCE_DIR}/runtime)
target_link_libraries(test_model_pixels PRIVATE p3d_pixel_harness p3d_reference p3d_core
                      GTest::gtest_main)
target_compile_options(test_model_pixels PRIVATE ${P3D_WARNINGS})
target_compile_definitions(test_model_pixels PRIVATE
                           P3D_MODEL_SKETCH="$<TARGET_FILE:p3d_pixels_model_sketch>")
add_dependencies(test_model_pixels p3d_pixels_model_sketch)
# Every test name starts with "models." so that `ctest -R models` selects them.
gtest_discover_tests(test_model_pixels TEST_PREFIX "models." DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS pixels TIMEOUT 60)

# The lighting written once (runtime/shading/lighting.h).
#  shading.one_source      each lighting function is defined in exactly that file, and no
#                          renderer includes the double-precision reference brdf.h
#  shading.half_diffuse    the renderers built again from a copy of runtime/ whose lighting.h
#                          halves the Lambert term (the one edit a student would make) change
#                          their pictures exactly as that edit predicts: the one file a
#                          student edits is the one that runs
add_test(NAME shading.one_source COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_one_source.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(shading.one_source PROPERTIES TIMEOUT 60)

# The variant: runtime/ copied (make_variant.cmake edits the copy's lighting.h), its shaders
# embedded again, both renderers compiled again (runtime/render and runtime/render/cpu: the API,
# the platform and the frame loop are the real ones), linked into the real `shininess` sketch.
set(V ${CMAKE_CURRENT_BINARY_DIR}/half_diffuse)
file(GLOB_RECURSE P3D_RUNTIME_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/runtime/*)
list(FILTER P3D_RUNTIME_FILES EXCLUDE REGEX "/runtime/(third_party|tools|api)/")
set(variant_sources)
foreach(f ${P3D_GL_SOURCES})
  string(REPLACE "${CMAKE_SOURCE_DIR}/runtime/" "${V}/runtime/" copy ${f})
  list(APPEND variant_sources ${copy})
endforeach()
set(variant_cpu_sources)
foreach(f ${P3D_CPU_SOURCES})
  string(REPLACE "${CMAKE_SOURCE_DIR}/runtime/" "${V}/runtime/" copy ${f})
  list(APPEND variant_cpu_sources ${copy})
endforeach()
set(variant_shaders)
foreach(f ${P3D_SHADERS})
  string(REPLACE "${CMAKE_SOURCE_DIR}/runtime/" "${V}/runtime/" copy ${f})
  list(APPEND variant_shaders ${copy})
endforeach()
add_custom_command(
  OUTPUT ${V}/copied.stamp ${variant_sources} ${variant_cpu_sources} ${variant_shaders}
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR}/runtime -DDST=${V}/runtime -DSTAMP=${V}/copied.stamp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/make_variant.cmake
  DEPENDS ${P3D_RUNTIME_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/make_variant.cmake
  COMMENT "Copying runtime/ with half the diffuse term" VERBATIM)
p3d_embed_shaders(${V}/generated/shaders_embedded.h ${variant_shaders})
p3d_add_renderers(p3d_gl_half_diffuse ${V}/generated ${variant_sources})
p3d_add_cpu_renderer(p3d_cpu_half_diffuse ${V}/runtime ${variant_cpu_sources})
add_library(p3d_half_diffuse STATIC $<TARGET_OBJECTS:p3d_runner>)
target_link_libraries(p3d_half_diffuse PUBLIC p3d_gl_half_diffuse p3d_cpu_half_diffuse p3d_platform p3d_core)
add_executable(p3d_shininess_half_diffuse ${CMAKE_SOURCE_DIR}/sketches/shininess.cpp)
target_link_libraries(p3d_shininess_half_diffuse PRIVATE p3d_half_diffuse)
set_target_properties(p3d_shininess_half_diffuse PROPERTIES OUTPUT_NAME shininess RUNTIME_OUTPUT_DIRECTORY ${V}/bin)

add_executable(test_half_diffuse test_half_diffuse.cpp)
target_include_directories(test_half_diffuse PRIVATE ${CMAKE_SOURCE_DIR}/runtime)
target_link_libraries(test_half_diffuse PRIVATE p3d_core GTest::gtest_main)
target_compile_options(test_half_diffuse PRIVATE ${P3D_WARNINGS})
target_compile_definitions(test_half_diffuse PRIVATE P3D_SHININESS="$<TARGET_FILE:shininess>"
                           P3D_SHININESS_VARIANT="$<TARGET_FILE:p3d_shininess_half_diffuse>")
add_dependencies(test_half_diffuse shininess p3d_shininess_half_diffuse)
gtest_discover_tests(test_half_diffuse TEST_PREFIX "shading." DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120)

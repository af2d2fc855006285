# The lighting written once (runtime/shading/lighting.h): each function defined in exactly
# that file, and the renderers built from it.
add_test(NAME shading.one_source COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_one_source.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(shading.one_source PROPERTIES TIMEOUT 60)

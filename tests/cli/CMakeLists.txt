# Command-line tests: the flags, exit codes and event timing every sketch executable has.
foreach(probe timing_probe throws_in_draw api_tour)
  add_executable(${probe} ${probe}.cpp)
  target_link_libraries(${probe} PRIVATE p3d)
endforeach()
# a libOSMesa whose contexts fail, for the context-creation failure tests
add_library(fake_osmesa SHARED fake_osmesa.cpp)
add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
                          $<TARGET_FILE:fake_osmesa>)
set_tests_properties(cli PROPERTIES TIMEOUT 300)  # (under ASan on a loaded 2-core machine: 30 s alone, 120+ beside hardcases)

# The .pde corpus (tests/pde/README.md): text sketches whose printed output is checked against
# a real Java run of the same sketch (OpenJDK 17, tests/pde/java), pixel sketches checked against
# hand-written C++ ports, the chapter's four sketches against their C++ ports, and sketches with
# unsupported or wrong Java checked for their one message at the right line.
function(p3d_pde_corpus kind)
  file(GLOB dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/*)
  foreach(dir ${dirs})
    get_filename_component(name ${dir} NAME)
    if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/${name}.pde)
      p3d_add_pde_sketch(pde${kind}_${name} ${dir} OUTPUT_NAME ${name}
                         OUTPUT_DIRECTORY ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/pde${kind})
    endif()
  endforeach()
endfunction()
p3d_pde_corpus(text)

# Printed output against Java's (exit code 77: no JDK here; scripts/deps.sh test installs it).
add_test(NAME pde_text
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_pde_text.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/pdetext
                 ${CMAKE_CURRENT_SOURCE_DIR}/text ${CMAKE_CURRENT_SOURCE_DIR}/java ${CMAKE_CURRENT_BINARY_DIR}/text)
set_tests_properties(pde_text PROPERTIES TIMEOUT 180 SKIP_RETURN_CODE 77)

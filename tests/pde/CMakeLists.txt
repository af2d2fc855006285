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

# Unsupported or wrong Java: one message, at the marked line.
add_test(NAME pde_errors
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_pde_errors.sh $<TARGET_FILE:pde2cpp>
                 ${CMAKE_CURRENT_SOURCE_DIR}/errors ${CMAKE_CURRENT_BINARY_DIR}/errors)

# Pixels against hand-written C++ ports (tests/pde/ports/<Name>_port.cpp), same input events;
# and the chapter's four sketches (sketches/pde) against their C++ ports (sketches/*.cpp).
p3d_pde_corpus(pixels)
file(GLOB P3D_PDE_PORTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ports/*.cpp)
foreach(src ${P3D_PDE_PORTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(pdeport_${name} ${src})
  target_link_libraries(pdeport_${name} PRIVATE p3d)
  target_compile_options(pdeport_${name} PRIVATE ${P3D_WARNINGS})
  set_target_properties(pdeport_${name} PROPERTIES OUTPUT_NAME ${name}
                        RUNTIME_OUTPUT_DIRECTORY ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/pdepixels)
endforeach()
add_test(NAME pde_pixels
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_pde_pixels.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
                 ${CMAKE_CURRENT_SOURCE_DIR}/pixels ${CMAKE_CURRENT_BINARY_DIR}/pixels)
set_tests_properties(pde_pixels PROPERTIES TIMEOUT 300)

# The installed package, used by a project outside the repository (and FetchContent).
add_test(NAME pde_install
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_pde_install.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/install)
set_tests_properties(pde_install PROPERTIES TIMEOUT 600)

# Java 17's digits of floats and doubles against a real Java run (needs the JDK: 77 skips).
add_executable(pde_number_text number_text.cpp)
target_include_directories(pde_number_text PRIVATE ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(pde_number_text PRIVATE p3d_core)
add_test(NAME pde_number
         COMMAND bash -c "command -v javac >/dev/null && command -v java >/dev/null || exit 77; \
mkdir -p '${CMAKE_CURRENT_BINARY_DIR}/number' && javac -d '${CMAKE_CURRENT_BINARY_DIR}/number' \
'${CMAKE_CURRENT_SOURCE_DIR}/java/NumberText.java' && java -cp '${CMAKE_CURRENT_BINARY_DIR}/number' NumberText 400000 \
| '$<TARGET_FILE:pde_number_text>'")
set_tests_properties(pde_number PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77)

# A C++ error in a translated sketch names the .pde file and line.
add_test(NAME pde_lines
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_pde_lines.sh ${CMAKE_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR}/sketches/pde/ambient pde_ambient)

# pde2cpp's tables (runtime/pde/library*.cpp) against processing.h and pde/java.h: a call of
# every entry, translated and compiled.
file(GLOB P3D_PDE_LIBRARY_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/runtime/pde/library*.cpp)
add_executable(pde_api_sketch api_sketch.cpp ${P3D_PDE_LIBRARY_SOURCES})
target_include_directories(pde_api_sketch PRIVATE ${PROJECT_SOURCE_DIR}/runtime/pde)
target_compile_options(pde_api_sketch PRIVATE ${P3D_WARNINGS})
add_test(NAME pde_api
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_pde_api.sh $<TARGET_FILE:pde_api_sketch> $<TARGET_FILE:pde2cpp>
                 ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/api)

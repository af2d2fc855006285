# p3d_add_sketch(<Name> <file.pde | file.cpp>...): a sketch executable from a student's own
# project, against the runtime (the installed package, or this source tree):
#
#   find_package(p3d REQUIRED)              # or FetchContent_MakeAvailable(p3d)
#   p3d_add_sketch(Bounce Bounce.pde Ball.pde)
#   p3d_add_sketch(Orbit orbit.cpp)
#
# .pde tabs go through pde2cpp (the first is the main tab; the others follow in alphabetical
# order, as Processing joins them) and are built with Java's integer arithmetic (-fwrapv);
# .cpp files are compiled as they are. A sketch may not mix the two.
function(p3d_add_sketch name)
  set(pde "")
  set(cpp "")
  foreach(f ${ARGN})
    get_filename_component(abs ${f} ABSOLUTE)
    if(abs MATCHES "\\.pde$")
      list(APPEND pde ${abs})
    else()
      list(APPEND cpp ${abs})
    endif()
  endforeach()
  if(pde AND cpp)
    message(FATAL_ERROR "p3d_add_sketch(${name}): give .pde tabs or .cpp files, not both")
  endif()
  if(pde)
    set(out ${CMAKE_CURRENT_BINARY_DIR}/p3d_sketch/${name}/${name}.cpp)
    add_custom_command(
      OUTPUT ${out}
      COMMAND p3d::pde2cpp -o ${out} --name ${name} ${pde}
      DEPENDS p3d::pde2cpp ${pde}
      COMMENT "pde2cpp ${name}"
      VERBATIM)
    add_executable(${name} ${out})
    target_link_libraries(${name} PRIVATE p3d::p3d p3d::java)
    target_compile_options(${name} PRIVATE -fwrapv)
    # one precompiled header (processing.h, pde/java.h) per project, shared by its sketches
    if(NOT TARGET p3d_sketch_pch)
      file(WRITE ${CMAKE_BINARY_DIR}/p3d_sketch_pch.cpp "// precompiled header holder\n")
      add_library(p3d_sketch_pch OBJECT ${CMAKE_BINARY_DIR}/p3d_sketch_pch.cpp)
      target_link_libraries(p3d_sketch_pch PRIVATE p3d::p3d p3d::java)
      target_compile_options(p3d_sketch_pch PRIVATE -fwrapv)
      target_precompile_headers(p3d_sketch_pch PRIVATE <processing.h> <pde/java.h>)
    endif()
    target_precompile_headers(${name} REUSE_FROM p3d_sketch_pch)
  else()
    add_executable(${name} ${cpp})
    target_link_libraries(${name} PRIVATE p3d::p3d)
  endif()
  # EXPORT_COMPILE_COMMANDS: the project's compile_commands.json lists the sketch, so an editor
  # (clangd) finds processing.h and the port's flags; the translated .cpp's #line directives send
  # it back to the .pde tabs.
  set_target_properties(${name} PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF
                                           EXPORT_COMPILE_COMMANDS ON)
endfunction()

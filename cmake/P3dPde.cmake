# Processing sketches (.pde) in the build: the translator, Java's semantics, and the sketch rule.
#
#   p3d_add_pde_sketch(<target> <folder> [OUTPUT_NAME <name>] [OUTPUT_DIRECTORY <dir>])
#       <folder>/<Name>.pde and the folder's other .pde tabs -> pde2cpp -> the executable.
#   p3d_add_pde_sketchbook(<folder>)
#       every <folder>/<Name>/<Name>.pde -> build/bin/<folder's name>/<Name> (target <folder>_<Name>).
#
# Translated sketches are built with -fwrapv: Java's int arithmetic wraps, C++'s would be
# undefined. They share one precompiled header (processing.h + pde/java.h) with the same flags.

# pde2cpp: no GL, no runtime; only the C++ standard library.
file(GLOB P3D_PDE2CPP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/../runtime/pde/*.cpp)
add_executable(pde2cpp ${P3D_PDE2CPP_SOURCES})
target_include_directories(pde2cpp PRIVATE ${CMAKE_CURRENT_LIST_DIR}/../runtime)  # core/utf8.h
target_compile_options(pde2cpp PRIVATE ${P3D_WARNINGS})

# p3d_java: what pde/java.h declares (Java's number text, exceptions with the .pde line, ...).
file(GLOB P3D_JAVA_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/../runtime/java/*.cpp)
add_library(p3d_java STATIC ${P3D_JAVA_SOURCES})
target_link_libraries(p3d_java PUBLIC p3d_core)
target_include_directories(p3d_java PRIVATE ${CMAKE_CURRENT_LIST_DIR}/../runtime)
# What links p3d_java is a translated sketch: -fwrapv gives Java's wrapping int arithmetic, and
# pde2cpp has already put Java's evaluation order into the C++ (C++17's sequencing), so g++'s
# -Wsequence-point and -Woverflow would only warn a student about Java that means what it says
# (i += i++; 46341 * 46341).
target_compile_options(p3d_java PRIVATE ${P3D_WARNINGS} PUBLIC -fwrapv -Wno-sequence-point -Wno-overflow)

# The names a project outside uses (cmake/P3dSketch.cmake), also in this tree and under FetchContent.
add_library(p3d::p3d ALIAS p3d)
add_library(p3d::java ALIAS p3d_java)
add_executable(p3d::pde2cpp ALIAS pde2cpp)
include(${CMAKE_CURRENT_LIST_DIR}/P3dSketch.cmake)

# One precompiled header for every translated sketch (a sketch reuses it: same flags).
set(P3D_PDE_PCH_SOURCE ${CMAKE_BINARY_DIR}/generated/pde_pch.cpp)
file(WRITE ${P3D_PDE_PCH_SOURCE}.in "// the precompiled header's own translation unit\n")
configure_file(${P3D_PDE_PCH_SOURCE}.in ${P3D_PDE_PCH_SOURCE} COPYONLY)
add_library(p3d_pde_pch OBJECT ${P3D_PDE_PCH_SOURCE})
target_link_libraries(p3d_pde_pch PRIVATE p3d_java)
target_compile_options(p3d_pde_pch PRIVATE ${P3D_WARNINGS})
target_precompile_headers(p3d_pde_pch PRIVATE <processing.h> <pde/java.h>)

function(p3d_add_pde_sketch target folder)
  cmake_parse_arguments(ARG "" "OUTPUT_NAME;OUTPUT_DIRECTORY" "" ${ARGN})
  get_filename_component(name ${folder} NAME)
  file(GLOB tabs CONFIGURE_DEPENDS ${folder}/*.pde ${folder}/*.java)
  set(cpp ${CMAKE_BINARY_DIR}/pde/${target}/${name}.cpp)
  add_custom_command(
    OUTPUT ${cpp}
    COMMAND pde2cpp -o ${cpp} ${folder}
    DEPENDS pde2cpp ${tabs}
    COMMENT "pde2cpp ${name}"
    VERBATIM)
  add_executable(${target} ${cpp})
  target_link_libraries(${target} PRIVATE p3d p3d_java)
  target_compile_options(${target} PRIVATE ${P3D_WARNINGS})
  target_precompile_headers(${target} REUSE_FROM p3d_pde_pch)
  if(ARG_OUTPUT_NAME)
    set_target_properties(${target} PROPERTIES OUTPUT_NAME ${ARG_OUTPUT_NAME})
  endif()
  if(ARG_OUTPUT_DIRECTORY)
    set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${ARG_OUTPUT_DIRECTORY})
  endif()
endfunction()

function(p3d_add_pde_sketchbook folder)
  get_filename_component(book ${folder} NAME)
  file(GLOB entries LIST_DIRECTORIES true CONFIGURE_DEPENDS ${folder}/*)
  foreach(entry ${entries})
    get_filename_component(name ${entry} NAME)
    if(IS_DIRECTORY ${entry} AND EXISTS ${entry}/${name}.pde)
      p3d_add_pde_sketch(${book}_${name} ${entry} OUTPUT_NAME ${name}
                         OUTPUT_DIRECTORY ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/${book})
    endif()
  endforeach()
endfunction()

# A sketch folder outside the repository (./run.sh path/to/MySketch sets this): built as
# build/run/<Name> from <Name>.pde (and its tabs) or <Name>.cpp (and the .cpp beside it).
set(P3D_SKETCH "" CACHE PATH "A sketch folder anywhere, built as build/run/<Name> (run.sh sets it)")
if(P3D_SKETCH AND IS_DIRECTORY ${P3D_SKETCH})
  get_filename_component(p3d_run_name ${P3D_SKETCH} NAME)
  if(EXISTS ${P3D_SKETCH}/${p3d_run_name}.pde)
    p3d_add_pde_sketch(run_${p3d_run_name} ${P3D_SKETCH} OUTPUT_NAME ${p3d_run_name}
                       OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/run)
  elseif(EXISTS ${P3D_SKETCH}/${p3d_run_name}.cpp)
    file(GLOB p3d_run_srcs CONFIGURE_DEPENDS ${P3D_SKETCH}/*.cpp)
    add_executable(run_${p3d_run_name} ${p3d_run_srcs})
    target_link_libraries(run_${p3d_run_name} PRIVATE p3d)
    set_target_properties(run_${p3d_run_name} PROPERTIES OUTPUT_NAME ${p3d_run_name}
                          RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/run)
  endif()
  # Built only when asked for (run.sh names it): the whole build and its tests do not depend
  # on the last sketch a student ran, which may have an error in it today.
  if(TARGET run_${p3d_run_name})
    set_target_properties(run_${p3d_run_name} PROPERTIES EXCLUDE_FROM_ALL ON)
  endif()
endif()

# A Processing-style C++ runtime (P3D semantics) for the shading chapter's sketches.
#
#   cmake -S . -B build && cmake --build build        (or ./run.sh, ./test.sh)
#
# Every executable lands in build/bin/. A new sketches/<name>.cpp or
# sketches/<name>/<name>.cpp becomes build/bin/<name> with no edit here.
cmake_minimum_required(VERSION 3.18)
project(p3d LANGUAGES C CXX)
# The repository's own build, or a part of a student's project (FetchContent, add_subdirectory):
# then only the runtime and p3d_add_sketch(), not the repository's sketches and tests.
string(COMPARE EQUAL "${CMAKE_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}" P3D_TOP_LEVEL)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)  # build/compile_commands.json, for editors

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(P3D_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(P3D_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(P3D_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
# Headless backends: built when their headers are there, opened at run time (dlopen), so the
# executables start even where a library is missing. Mesa 25.1+ has EGL but no OSMesa.
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
pkg_check_modules(EGL IMPORTED_TARGET egl)
if(NOT OSMESA_FOUND AND NOT EGL_FOUND)
  message(WARNING "Neither OSMesa nor EGL headers found: only the window backend is built; "
                  "headless runs will say that headless rendering is unavailable.")
endif()
find_package(PNG REQUIRED)
find_package(glm REQUIRED)
# text(): FreeType rasterises the glyphs (Debian libfreetype-dev; font: fonts-dejavu-core).
find_package(Freetype REQUIRED)

set(P3D_WARNINGS -Wall -Wextra -Wno-unused-parameter)

# --- GL loader (glad 2, generated offline: see runtime/third_party/glad/README.md) --------------
add_library(glad STATIC runtime/third_party/glad/src/gl.c)
target_include_directories(glad PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/runtime/third_party/glad/include>)
set_target_properties(glad PROPERTIES POSITION_INDEPENDENT_CODE ON)

# --- Shaders embedded as C++ strings (runtime/render/shaders/*.glsl|vert|frag) -----------------
# With them the lighting source the CPU renderer compiles as C++ (runtime/shading/lighting.h)
# and the model ids (runtime/include/p3d_shading_ids.h): the GL shaders compile the same text.
# p3d_embed_shaders(<header> <files...>) writes them into <header> (tests/shading embeds an
# edited copy the same way).
function(p3d_embed_shaders header)
  string(REPLACE ";" "|" list "${ARGN}")
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} -DOUT=${header} -DFILES=${list} -P ${PROJECT_SOURCE_DIR}/runtime/render/embed_shaders.cmake
    DEPENDS ${ARGN} ${PROJECT_SOURCE_DIR}/runtime/render/embed_shaders.cmake
    COMMENT "Embedding shaders into ${header}" VERBATIM)
endfunction()
file(GLOB P3D_SHADERS CONFIGURE_DEPENDS runtime/render/shaders/*)
list(APPEND P3D_SHADERS ${PROJECT_SOURCE_DIR}/runtime/shading/lighting.h
     ${PROJECT_SOURCE_DIR}/runtime/include/p3d_shading_ids.h)
p3d_embed_shaders(${CMAKE_BINARY_DIR}/generated/shaders_embedded.h ${P3D_SHADERS})

# --- p3d_core: the Processing API and its state; no GL, no window (unit-testable) --------------
file(GLOB P3D_CORE_SOURCES CONFIGURE_DEPENDS runtime/core/*.cpp runtime/api/*.cpp)
add_library(p3d_core STATIC ${P3D_CORE_SOURCES})
target_include_directories(p3d_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/runtime/include>
                           $<INSTALL_INTERFACE:include> PRIVATE runtime)
target_link_libraries(p3d_core PUBLIC glm::glm PNG::PNG Freetype::Freetype)
target_compile_options(p3d_core PRIVATE ${P3D_WARNINGS})

# --- p3d_platform: the backends (window: GLFW; headless GL: OSMesa, EGL) ------------------------
file(GLOB P3D_PLATFORM_SOURCES CONFIGURE_DEPENDS runtime/platform/*.cpp)
if(NOT OSMESA_FOUND)
  list(REMOVE_ITEM P3D_PLATFORM_SOURCES ${PROJECT_SOURCE_DIR}/runtime/platform/platform_osmesa.cpp)
endif()
if(NOT EGL_FOUND)
  list(REMOVE_ITEM P3D_PLATFORM_SOURCES ${PROJECT_SOURCE_DIR}/runtime/platform/platform_egl.cpp)
endif()
add_library(p3d_platform STATIC ${P3D_PLATFORM_SOURCES})
if(OSMESA_FOUND)
  target_compile_definitions(p3d_platform PRIVATE P3D_HAVE_OSMESA=1)
  target_include_directories(p3d_platform PRIVATE ${OSMESA_INCLUDE_DIRS})
endif()
if(EGL_FOUND)
  target_compile_definitions(p3d_platform PRIVATE P3D_HAVE_EGL=1)
  target_include_directories(p3d_platform PRIVATE ${EGL_INCLUDE_DIRS})
endif()
# Never link libGL: GLFW loads it itself, and linking it breaks OSMesa. OSMesa and EGL are
# not linked either: the backends dlopen them.
target_link_libraries(p3d_platform PUBLIC p3d_core glad PkgConfig::GLFW ${CMAKE_DL_LIBS})
target_compile_options(p3d_platform PRIVATE ${P3D_WARNINGS})

# --- p3d_gl: the renderers (runtime/render) -----------------------------------------------------
# p3d_add_renderers(<target> <generated dir> <sources...>): the one place the lighting source
# is compiled in (as GLSL through the embedded header, as C++ by the CPU renderer);
# tests/shading builds a second one from an edited copy.
find_package(Threads REQUIRED)
function(p3d_add_renderers target generated)
  add_library(${target} STATIC ${ARGN} ${generated}/shaders_embedded.h)
  target_include_directories(${target} PRIVATE ${generated})
  target_link_libraries(${target} PUBLIC p3d_core p3d_platform glad Threads::Threads)
  target_compile_options(${target} PRIVATE ${P3D_WARNINGS})
endfunction()
file(GLOB P3D_GL_SOURCES CONFIGURE_DEPENDS runtime/render/*.cpp)
p3d_add_renderers(p3d_gl ${CMAKE_BINARY_DIR}/generated ${P3D_GL_SOURCES})

# --- p3d_cpu: the CPU renderer (runtime/render/cpu); no GL, no window -------------------------
# p3d_add_cpu_renderer(<target> <runtime dir> <sources...>): its includes resolve in <runtime dir>,
# so tests/shading's edited copy of runtime/ compiles its own lighting.h into its own CPU renderer.
# -ffp-contract=off: a product and a sum stay two roundings, as llvmpipe runs the GLSL (window
# positions equal GL's to the bit), and the SIMD and scalar lanes give the same bits.
# -fno-ipa-modref: GCC 12's interprocedural mod/ref analysis drops the stores of an array of lane
# structs that the called function then reads (Debian 12's GCC 12.2, in the plain C++ lanes at
# -O2/-O3: CpuRaster.SseLanesEqualTheScalarLanes fails without this flag). Off for this library.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-fno-ipa-modref P3D_HAVE_NO_IPA_MODREF)
function(p3d_add_cpu_renderer target root)
  add_library(${target} STATIC ${ARGN})
  target_include_directories(${target} PRIVATE ${root})
  target_link_libraries(${target} PUBLIC p3d_core Threads::Threads)
  target_compile_options(${target} PRIVATE ${P3D_WARNINGS} -ffp-contract=off)
  if(P3D_HAVE_NO_IPA_MODREF)
    target_compile_options(${target} PRIVATE -fno-ipa-modref)
  endif()
endfunction()
file(GLOB P3D_CPU_SOURCES CONFIGURE_DEPENDS runtime/render/cpu/*.cpp)
p3d_add_cpu_renderer(p3d_cpu ${PROJECT_SOURCE_DIR}/runtime ${P3D_CPU_SOURCES})

# --- p3d: main() and the frame loop; a sketch links this ----------------------------------------
add_library(p3d_runner OBJECT runtime/main/runner.cpp runtime/main/options.cpp runtime/main/surface.cpp
                              runtime/main/present.cpp runtime/main/guard.cpp runtime/main/process_setup.cpp
                              runtime/main/probe_view.cpp)
target_include_directories(p3d_runner PRIVATE runtime)
target_link_libraries(p3d_runner PRIVATE p3d_core glad)
target_compile_options(p3d_runner PRIVATE ${P3D_WARNINGS})
add_library(p3d STATIC $<TARGET_OBJECTS:p3d_runner>)
target_link_libraries(p3d PUBLIC p3d_gl p3d_cpu p3d_platform p3d_core)

# Processing's .pde sketches: pde2cpp, p3d_java, p3d_add_pde_sketch() (cmake/P3dPde.cmake).
include(cmake/P3dPde.cmake)

# p3d_add_sketches(<dir>): each <dir>/<name>.cpp and <dir>/<name>/<name>.cpp (with every
# .cpp beside it) becomes the executable <name>; so does a Processing sketch folder
# <dir>/<name>/<name>.pde (with its other tabs); a folder of such sketch folders
# <dir>/<book>/<name>/<name>.pde becomes build/bin/<book>/<name>.
function(p3d_add_sketches dir)
  file(GLOB singles CONFIGURE_DEPENDS ${dir}/*.cpp)
  foreach(src ${singles})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE p3d)
    target_compile_options(${name} PRIVATE ${P3D_WARNINGS})
  endforeach()
  file(GLOB folders LIST_DIRECTORIES true CONFIGURE_DEPENDS ${dir}/*)
  foreach(folder ${folders})
    get_filename_component(name ${folder} NAME)
    if(IS_DIRECTORY ${folder} AND EXISTS ${folder}/${name}.cpp)
      file(GLOB srcs CONFIGURE_DEPENDS ${folder}/*.cpp)
      add_executable(${name} ${srcs})
      target_link_libraries(${name} PRIVATE p3d)
      target_compile_options(${name} PRIVATE ${P3D_WARNINGS})
    elseif(IS_DIRECTORY ${folder} AND EXISTS ${folder}/${name}.pde)
      p3d_add_pde_sketch(${name} ${folder})
    elseif(IS_DIRECTORY ${folder})
      p3d_add_pde_sketchbook(${folder})
    endif()
  endforeach()
endfunction()

if(P3D_TOP_LEVEL)
  p3d_add_sketches(${PROJECT_SOURCE_DIR}/sketches)
  p3d_add_sketches(${PROJECT_SOURCE_DIR}/examples)
  add_subdirectory(runtime/tools)

  include(CTest)
  if(BUILD_TESTING)
    add_subdirectory(tests)
  endif()
endif()

include(cmake/P3dInstall.cmake)  # cmake --install: find_package(p3d) for a student's project

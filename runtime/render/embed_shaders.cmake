# Writes OUT: one `inline constexpr const char* <name>` per shader file in FILES, so the
# shaders stay readable .glsl files in the tree and need no file I/O at run time.
string(REPLACE "|" ";" FILES "${FILES}")
set(text "// Generated from runtime/render/shaders, runtime/shading/lighting.h and runtime/include/p3d_shading_ids.h by embed_shaders.cmake. Do not edit.\n#pragma once\nnamespace p3d::glsl {\n")
foreach(f ${FILES})
  get_filename_component(n ${f} NAME)
  string(MAKE_C_IDENTIFIER ${n} id)
  file(READ ${f} body)
  string(APPEND text "inline constexpr const char* ${id} = R\"GLSL(${body})GLSL\";\n")
endforeach()
string(APPEND text "}  // namespace p3d::glsl\n")
file(WRITE ${OUT} "${text}")

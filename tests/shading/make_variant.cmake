# make_variant.cmake - a copy of runtime/ (SRC) in DST with one edit of the lighting source,
# as a student would make it: the Lambert term max(0, N.L) halved in lighting.h. Fails when
# the text to edit is not there (the test would then prove nothing).
#   cmake -DSRC=<runtime dir> -DDST=<dir> -DSTAMP=<file> -P make_variant.cmake
file(GLOB_RECURSE files RELATIVE ${SRC} ${SRC}/*)
foreach(f ${files})
  if(NOT f MATCHES "^(third_party|tools|api)/")
    configure_file(${SRC}/${f} ${DST}/${f} COPYONLY)
  endif()
endforeach()
set(lighting ${DST}/shading/lighting.h)
file(READ ${lighting} text)
set(from "return max(0.0f, dot(lightDir, vecNormal));")
set(to "return 0.5f * max(0.0f, dot(lightDir, vecNormal));  // the variant: half the diffuse light")
string(FIND "${text}" "${from}" at)
if(at LESS 0)
  message(FATAL_ERROR "make_variant.cmake: lambertFactor() in ${SRC}/shading/lighting.h no longer reads '${from}'")
endif()
string(REPLACE "${from}" "${to}" text "${text}")
file(WRITE ${lighting} "${text}")
file(WRITE ${STAMP} "")

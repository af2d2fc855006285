# Fuzz targets (libFuzzer): the --events parser and random sequences of Processing API calls
# against a recording renderer. Off by default; clang only.
#
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DP3D_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo
#   cmake --build build-fuzz --target fuzz_events fuzz_api
#   tests/fuzz/run_fuzzers.sh build-fuzz 60
option(P3D_FUZZ "Build the libFuzzer targets (clang only)" OFF)

if(P3D_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(WARNING "P3D_FUZZ needs clang (libFuzzer); the fuzz targets are not built")
  else()
    # The runtime sources are compiled into each target with the fuzzer's coverage
    # instrumentation and the sanitizers (p3d_core itself is built without them).
    file(GLOB P3D_FUZZ_RUNTIME_SOURCES CONFIGURE_DEPENDS
         ${CMAKE_SOURCE_DIR}/runtime/core/*.cpp ${CMAKE_SOURCE_DIR}/runtime/api/*.cpp)
    set(P3D_FUZZ_COMPILE -fsanitize=fuzzer-no-link,address,undefined
        -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
    set(P3D_FUZZ_LINK -fsanitize=fuzzer,address,undefined)
    foreach(target fuzz_events fuzz_api)
      add_executable(${target} ${target}.cpp ${P3D_FUZZ_RUNTIME_SOURCES})
      target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR}/runtime
                                 ${CMAKE_SOURCE_DIR}/runtime/include)
      target_link_libraries(${target} PRIVATE glm::glm PNG::PNG Freetype::Freetype)
      target_compile_options(${target} PRIVATE ${P3D_FUZZ_COMPILE})
      target_link_options(${target} PRIVATE ${P3D_FUZZ_LINK})
    endforeach()
  endif()
endif()

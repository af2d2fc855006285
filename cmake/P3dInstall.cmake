# cmake --install: the runtime as a CMake package (lib/cmake/p3d): headers, the static
# libraries a sketch links, pde2cpp, and p3d_add_sketch() (cmake/P3dSketch.cmake). A student's
# project then builds sketches with find_package(p3d) (tests/pde/consumer shows one).
include(CMakePackageConfigHelpers)
include(GNUInstallDirs)
set(p3d_install_targets p3d p3d_gl p3d_core glad p3d_java pde2cpp)
foreach(t p3d_cpu p3d_platform p3d_shading)  # the renderers' and backends' libraries, where the build has them
  if(TARGET ${t})
    list(APPEND p3d_install_targets ${t})
  endif()
endforeach()
# exported as p3d::p3d, p3d::java, p3d::pde2cpp (and p3d::core, p3d::gl, ... that they link)
set_target_properties(p3d_java PROPERTIES EXPORT_NAME java)
set_target_properties(p3d_gl PROPERTIES EXPORT_NAME gl)
set_target_properties(p3d_core PROPERTIES EXPORT_NAME core)
foreach(t p3d_cpu p3d_platform p3d_shading)
  if(TARGET ${t})
    string(REPLACE "p3d_" "" short ${t})
    set_target_properties(${t} PROPERTIES EXPORT_NAME ${short})
  endif()
endforeach()
install(TARGETS ${p3d_install_targets} EXPORT p3dTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/runtime/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT p3dTargets NAMESPACE p3d:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/p3d)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/p3dConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/p3dConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/p3d)
install(FILES ${CMAKE_BINARY_DIR}/p3dConfig.cmake ${PROJECT_SOURCE_DIR}/cmake/P3dSketch.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/p3d)

# The same project with the runtime taken by FetchContent from a source folder (or a Git URL:
# FetchContent_Declare(p3d GIT_REPOSITORY <url> GIT_TAG <tag>)).
cmake_minimum_required(VERSION 3.18)
project(orbit_fetch LANGUAGES C CXX)
include(FetchContent)
FetchContent_Declare(p3d SOURCE_DIR ${P3D_SOURCE})
FetchContent_MakeAvailable(p3d)
p3d_add_sketch(Orbit ${CMAKE_CURRENT_SOURCE_DIR}/../consumer/Orbit.pde ${CMAKE_CURRENT_SOURCE_DIR}/../consumer/Moon.pde)

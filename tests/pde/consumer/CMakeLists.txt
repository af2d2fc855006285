# A student's own project, outside the repository, built against the installed runtime
# (cmake --install build --prefix DIR; then cmake -S . -B b -DCMAKE_PREFIX_PATH=DIR).
cmake_minimum_required(VERSION 3.18)
project(orbit_sketches LANGUAGES C CXX)
find_package(p3d REQUIRED)
p3d_add_sketch(Orbit Orbit.pde Moon.pde)  # a Processing sketch, two tabs
p3d_add_sketch(spin spin.cpp)             # a C++ sketch

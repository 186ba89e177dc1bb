# A project outside GraspSim that uses only its installed package: run by
# tests/install/run_consumer_test.cmake against a fresh `cmake --install`.
cmake_minimum_required(VERSION 3.16)
project(GraspSimConsumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(GraspSim REQUIRED)

add_executable(graspsim_consumer main.cc)
target_link_libraries(graspsim_consumer PRIVATE graspsim::core graspsim::io_inventor)
# Built with GRASPSIM_BUILD_GUI: the offscreen renderer, whose OSMesa shim is an installed shared
# library the executable must find and keep.
if(TARGET graspsim::render_offscreen)
  target_link_libraries(graspsim_consumer PRIVATE graspsim::render_offscreen)
  target_compile_definitions(graspsim_consumer PRIVATE GRASPSIM_CONSUMER_RENDERS)
endif()

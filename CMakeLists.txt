cmake_minimum_required(VERSION 3.16)
project(isph2 VERSION 0.1.0 LANGUAGES CXX)

option(ISPH2_BUILD_VTK "Build the VTK filters and the Python module (needs ParaView 5.11's VTK)" ON)
option(ISPH2_BUILD_PARAVIEW_PLUGIN "Build the ParaView plugin" ON)
option(ISPH2_BUILD_TESTS "Build the tests" ON)
option(ISPH2_BUILD_BENCH "Build the benchmarks" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

include(Isph2Warnings)
include(CTest)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)

add_subdirectory(src)

if(ISPH2_BUILD_VTK)
  add_subdirectory(vtkfilters)
endif()
if(ISPH2_BUILD_TESTS AND BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(ISPH2_BUILD_BENCH)
  add_subdirectory(bench)
endif()

find_package(Catch2 2 REQUIRED)
include(Catch)
add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(cases)
add_subdirectory(app)
add_subdirectory(validation)
if(ISPH2_BUILD_VTK)
  add_subdirectory(vtk)
  add_subdirectory(python)
  add_subdirectory(rendering)
endif()
# The core's include order (docs/architecture.md, section 2). A test name with spaces needs
# CMP0110 (CMake 3.19).
if(POLICY CMP0110)
  cmake_policy(SET CMP0110 NEW)
endif()
add_test(NAME "core: layering" COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layering_check.py
                                       ${PROJECT_SOURCE_DIR}/src)

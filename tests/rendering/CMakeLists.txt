# Rendering tests (issue 5): the OSMesa window from C++, and pvbatch/pvpython scripts
# through the launchers, all with DISPLAY unset; the Xvfb fallback for comparison.
if(POLICY CMP0110)
  cmake_policy(SET CMP0110 NEW)
endif()
set(_launch "${ISPH2_LAUNCHER_DIR}")
set(_here "${CMAKE_CURRENT_SOURCE_DIR}")
set(_out "${CMAKE_CURRENT_BINARY_DIR}/out")

if(NOT TARGET ISPH2::Rendering)
  message(STATUS "isph2: no ISPH2::Rendering (OSMesa missing): rendering tests skipped")
  return()
endif()

# --- C++: the OSMesa window renders known scenes -------------------------------------
find_package(VTK REQUIRED
  COMPONENTS CommonCore CommonDataModel FiltersSources RenderingCore RenderingOpenGL2
             RenderingUI)
add_executable(isph2_rendering_tests main.cpp test_osmesa_window.cpp)
# libOSMesa first on the link line (kept even if --as-needed is the default), so that the
# GL 1.x symbols VTK calls directly bind to OSMesa, not to GLVND's libOpenGL.
target_link_libraries(isph2_rendering_tests PRIVATE
  "-Wl,--no-as-needed" "${ISPH2_OSMESA_LIBRARY}" "-Wl,--as-needed"
  ISPH2::Rendering VTK::CommonCore VTK::CommonDataModel VTK::FiltersSources
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingUI Catch2::Catch2)
catch_discover_tests(isph2_rendering_tests TEST_PREFIX "render: "
  PROPERTIES ENVIRONMENT_MODIFICATION "DISPLAY=unset:")

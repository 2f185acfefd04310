# ISPH2::Rendering (docs/architecture.md section 4): off-screen rendering through OSMesa, with
# no X server. ParaView's VTK here knows only X (vtkXOpenGLRenderWindow); this module adds
# an OSMesa render window, the GLX shim VTK's GLEW needs to initialise under OSMesa, and an
# object factory that, once the library is loaded (LD_PRELOAD by the launchers), makes
# vtkRenderWindow::New() return the OSMesa window. The pieces and why each is needed are in
# docs/environment.md, "Off-screen rendering".
#
# A module of its own, separate from ISPH2::Filters, so that the filters and the Python
# package never pull in OpenGL, and so that the library can be preloaded on its own.
#
# The rendering modules link X11::X11, GLEW::GLEW and OpenGL targets, which the parent's
# component-restricted find_package did not create; the VTK targets were imported there,
# and CMake resolves their link interface in that directory. Global imported targets
# (CMake 3.24) make the ones found here visible to it.
set(CMAKE_FIND_PACKAGE_TARGETS_GLOBAL ON)
find_package(VTK REQUIRED
  COMPONENTS CommonCore RenderingCore RenderingOpenGL2 RenderingUI
  HINTS "${_isph2_pv_vtk_dir}")

find_path(ISPH2_OSMESA_INCLUDE_DIR GL/osmesa.h)
find_library(ISPH2_OSMESA_LIBRARY OSMesa)
if(NOT ISPH2_OSMESA_INCLUDE_DIR OR NOT ISPH2_OSMESA_LIBRARY)
  # Not fatal: the launchers then render through Xvfb, as before this module existed.
  message(WARNING "isph2: OSMesa not found (GL/osmesa.h, libOSMesa): no ISPH2::Rendering, "
                  "the launchers will use Xvfb; install libosmesa6-dev "
                  "(scripts/install-deps.sh)")
  set(ISPH2_RENDERING_LIBRARY_FILE "" CACHE INTERNAL "")
  return()
endif()

vtk_module_scan(
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/ISPH2Rendering/vtk.module"
  REQUEST_MODULES ISPH2::Rendering
  PROVIDES_MODULES isph2_rendering_modules
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${isph2_rendering_modules}
  PACKAGE isph2_rendering
  INSTALL_EXPORT ISPH2Rendering
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/isph2"
  INSTALL_HEADERS OFF)

# The library the launchers preload (build/lib/libISPH2Rendering.so).
set(ISPH2_RENDERING_LIBRARY_FILE
    "${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/${CMAKE_SHARED_LIBRARY_PREFIX}ISPH2Rendering${CMAKE_SHARED_LIBRARY_SUFFIX}"
    CACHE INTERNAL "")

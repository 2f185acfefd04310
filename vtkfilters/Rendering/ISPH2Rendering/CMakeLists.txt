# vtkISPH2OSMesaRenderWindow and the factory that makes it the default render window. The
# GLX shim is a plain source: it exports C functions (glXGetProcAddressARB and a few fake
# GLX calls) and has no class of its own.
vtk_module_add_module(ISPH2::Rendering
  CLASSES
    vtkISPH2OSMesaRenderWindow
    vtkISPH2OSMesaFactory
  SOURCES
    vtkISPH2GLXShim.cxx)
vtk_module_include(ISPH2::Rendering PRIVATE "${ISPH2_OSMESA_INCLUDE_DIR}")
# libOSMesa first and kept even if no symbol of it looked needed, so that the GL 1.x calls
# VTK makes directly (glClear, glViewport, ...) bind to OSMesa and not to GLVND's libOpenGL,
# which has no context here (docs/environment.md, "Off-screen rendering").
vtk_module_link(ISPH2::Rendering
  PUBLIC "-Wl,--no-as-needed" "${ISPH2_OSMESA_LIBRARY}" "-Wl,--as-needed")
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  vtk_module_compile_options(ISPH2::Rendering PRIVATE -Wall -Wextra -Wshadow)
endif()

# The VTK layer (docs/architecture.md section 4): module ISPH2::Filters, its Python package
# `isph2`, the ParaView plugin and the launchers, all usable from the build tree.
#
# Everything builds against ParaView's bundled VTK (libvtk*-pv5.11): classes built against
# Debian's own VTK 9.1 cannot be loaded into pvpython (docs/environment.md). The find_package
# calls name components so that only the third-party packages they need are looked up.

# ParaView's config looks for MPI's C bindings, which needs the C language.
enable_language(C)

set(_isph2_pv_vtk_dir "/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk")
if(ISPH2_BUILD_PARAVIEW_PLUGIN)
  find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingCore)
endif()
find_package(VTK REQUIRED
  COMPONENTS CommonCore CommonDataModel CommonExecutionModel Python WrappingPythonCore
  HINTS "${_isph2_pv_vtk_dir}")
if(NOT VTK_DIR MATCHES "paraview")
  message(FATAL_ERROR "VTK_DIR = ${VTK_DIR} is not ParaView's VTK; set "
                      "VTK_DIR=${_isph2_pv_vtk_dir} (classes built against another VTK "
                      "cannot be loaded into pvpython)")
endif()
message(STATUS "isph2: VTK ${VTK_VERSION} from ${VTK_DIR}")

# Shared libraries in build/lib, the Python package in build/lib/python/isph2, plugin in
# build/lib/paraview-plugins/ISPH2; nothing needs installing to be used.
include(GNUInstallDirs)
set(BUILD_SHARED_LIBS ON)
set(ISPH2_PYTHON_DIR "${CMAKE_BINARY_DIR}/lib/python" CACHE INTERNAL "")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

vtk_module_scan(
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/ISPH2Filters/vtk.module"
  REQUEST_MODULES ISPH2::Filters
  PROVIDES_MODULES isph2_modules
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${isph2_modules}
  INSTALL_EXPORT ISPH2
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/isph2"
  ENABLE_WRAPPING ON
  INSTALL_HEADERS OFF)

find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
vtk_module_wrap_python(
  MODULES ${isph2_modules}
  TARGET ISPH2::Python
  PYTHON_PACKAGE isph2
  MODULE_DESTINATION "lib/python"
  LIBRARY_DESTINATION "lib"
  BUILD_STATIC OFF
  INSTALL_HEADERS OFF)

if(ISPH2_BUILD_PARAVIEW_PLUGIN)
  paraview_plugin_scan(
    PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/plugin/paraview.plugin"
    PROVIDES_PLUGINS isph2_plugins
    ENABLE_BY_DEFAULT ON)
  paraview_plugin_build(
    PLUGINS ${isph2_plugins}
    TARGET ISPH2::Plugins
    RUNTIME_DESTINATION bin
    LIBRARY_DESTINATION lib
    LIBRARY_SUBDIRECTORY paraview-plugins
    INSTALL_HEADERS OFF
    DISABLE_XML_DOCUMENTATION ON)
  set(ISPH2_PLUGIN_DIR "${CMAKE_BINARY_DIR}/lib/paraview-plugins/ISPH2")
  set(ISPH2_PLUGIN_FILE "${ISPH2_PLUGIN_DIR}/ISPH2.so")
else()
  set(ISPH2_PLUGIN_DIR "")
  set(ISPH2_PLUGIN_FILE "")
endif()
set(ISPH2_PLUGIN_FILE "${ISPH2_PLUGIN_FILE}" CACHE INTERNAL "")
set(ISPH2_PLUGIN_XML "${CMAKE_CURRENT_SOURCE_DIR}/plugin/ISPH2Filters.xml" CACHE INTERNAL "")

add_subdirectory(python)
add_subdirectory(Rendering)  # OSMesa rendering without X (issue 5)
add_subdirectory(launchers)

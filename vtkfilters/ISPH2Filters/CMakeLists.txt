# The module's classes. vtkISPH2Conversion is private: it holds the core types, so it is
# neither wrapped nor installed.
vtk_module_add_module(ISPH2::Filters
  CLASSES
    vtkISPH2PointCloudAlgorithm
    vtkISPH2FreeSurfaceDetector
    vtkISPH2Derivatives
  SOURCES
    vtkISPH2Conversion.cxx
  PRIVATE_HEADERS
    vtkISPH2Conversion.h)
vtk_module_link(ISPH2::Filters PRIVATE ISPH2::core)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  vtk_module_compile_options(ISPH2::Filters PRIVATE -Wall -Wextra -Wshadow)
endif()

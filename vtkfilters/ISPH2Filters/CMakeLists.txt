# The module's classes. vtkISPH2Conversion, vtkISPH2StateConversion and vtkISPH2StateRunner
# are private: they hold the core types, so they are neither wrapped nor installed.
vtk_module_add_module(ISPH2::Filters
  CLASSES
    vtkISPH2PointCloudAlgorithm
    vtkISPH2FreeSurfaceDetector
    vtkISPH2Derivatives
    vtkISPH2Source
    vtkISPH2Step
    vtkISPH2PressureVisualiser
    vtkISPH2H5PartWriter
  SOURCES
    vtkISPH2Conversion.cxx
    vtkISPH2StateConversion.cxx
    vtkISPH2StateRunner.cxx
  PRIVATE_HEADERS
    vtkISPH2Conversion.h
    vtkISPH2StateConversion.h
    vtkISPH2StateRunner.h)
# isph2_io links ParaView's own HDF5 build (libhdf5_openmpi), so pvpython loads one HDF5.
vtk_module_link(ISPH2::Filters PRIVATE ISPH2::core ISPH2::io)
# Built-in scene names (vtkISPH2Source CaseFile = "hydrostatic") are the source tree's cases.
vtk_module_definitions(ISPH2::Filters PRIVATE "ISPH2_CASES_DIR=\"${PROJECT_SOURCE_DIR}/cases\"")
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  vtk_module_compile_options(ISPH2::Filters PRIVATE -Wall -Wextra -Wshadow)
endif()

# Catch2 tests of the VTK filters (ISPH2::Filters) on small inputs. VTK's imported targets
# are directory-scoped, so look the components up again (VTK_DIR is cached by vtkfilters).
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel CommonExecutionModel)
add_executable(isph2_vtk_tests
  main.cpp
  test_support.hpp
  test_free_surface_detector.cpp
  test_derivatives.cpp
  test_bad_input.cpp)
target_link_libraries(isph2_vtk_tests PRIVATE ISPH2::Filters VTK::CommonCore
                                              VTK::CommonDataModel VTK::CommonExecutionModel
                                              Catch2::Catch2)
catch_discover_tests(isph2_vtk_tests TEST_PREFIX "vtk: ")

# The VTK-free numerical core.
add_library(isph2_core STATIC
  particles/particle_set.cpp
  kernels/kernels.cpp
  neighbours/neighbour_list.cpp
  operators/geometry.cpp
  operators/basic_operators.cpp
  operators/sph2_operators.cpp
  operators/point_cloud.cpp
  surface/free_surface.cpp
)
add_library(ISPH2::core ALIAS isph2_core)
target_include_directories(isph2_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(isph2_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
isph2_set_warnings(isph2_core)

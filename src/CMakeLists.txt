# The VTK-free numerical core.
find_package(tomlplusplus REQUIRED)
# SuiteSparse UMFPACK (Debian's libsuitesparse-dev ships no CMake config).
find_path(UMFPACK_INCLUDE_DIR umfpack.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(UMFPACK_LIBRARY umfpack REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
# Spectra (Debian's libspectra-dev, header-only): Arnoldi for `isph2 analyse`.
find_path(SPECTRA_INCLUDE_DIR Spectra/GenEigsSolver.h)
if(NOT SPECTRA_INCLUDE_DIR)
  message(FATAL_ERROR "Spectra not found (Spectra/GenEigsSolver.h): apt-get install libspectra-dev "
                      "(scripts/install-deps.sh installs it)")
endif()

add_library(isph2_core STATIC
  particles/particle_set.cpp
  kernels/kernels.cpp
  neighbours/neighbour_cache.cpp
  neighbours/neighbour_list.cpp
  operators/geometry.cpp
  operators/basic_operators.cpp
  operators/sph2_operators.cpp
  pointcloud/point_cloud.cpp
  operators/compatible_kernel.cpp
  operators/sbp_kernel.cpp
  surface/free_surface.cpp
  surface/surface_plane.cpp
  settings/scheme_settings.cpp
  cases/initial_fields.cpp
  solver/step_checks.cpp
  solver/time_step.cpp
  solver/observables.cpp
  solver/wave_gauges.cpp
  solver/solitary_wave.cpp
  solver/simulation.cpp
  solver/projection_parts.cpp
  solver/projection_probe.cpp
  solver/step_map_probe.cpp
  cases/scene_builder.cpp
  pressure/linear_solver.cpp
  pressure/ppe.cpp
  pressure/composite_ppe.cpp
  pressure/exact_ppe.cpp
  physics/momentum.cpp
  physics/shifting.cpp
  physics/wall_guard.cpp
  physics/piston.cpp
  cases/case_definition.cpp
  cases/case_loader.cpp
  cases/wavemaker_loader.cpp
  cases/case_file.cpp
  cases/case_diff.cpp
)
add_library(ISPH2::core ALIAS isph2_core)
target_include_directories(isph2_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(isph2_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX tomlplusplus::tomlplusplus
                                  PRIVATE ${UMFPACK_LIBRARY} ${CHOLMOD_LIBRARY})
target_include_directories(isph2_core PRIVATE ${UMFPACK_INCLUDE_DIR} ${SPECTRA_INCLUDE_DIR})
isph2_set_warnings(isph2_core)

# hypre (Debian's libhypre-dev, built with OpenMPI; no CMake config or pkg-config file):
# BoomerAMG for the PPE (solver.type gmres_amg / bicgstab_amg). Optional: without it the
# Eigen and UMFPACK solvers remain and those types are rejected with a clear error.
option(ISPH2_WITH_HYPRE "Build the hypre BoomerAMG pressure solvers (needs libhypre-dev)" ON)
if(ISPH2_WITH_HYPRE)
  find_path(HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre)
  find_library(HYPRE_LIBRARY HYPRE)
  # MPI's C API through the C++ compiler (the project enables no C): no C++ bindings.
  set(MPI_CXX_SKIP_MPICXX TRUE)
  find_package(MPI COMPONENTS CXX)
  if(HYPRE_INCLUDE_DIR AND HYPRE_LIBRARY AND MPI_CXX_FOUND)
    message(STATUS "isph2_core: hypre ${HYPRE_LIBRARY} (solver.type gmres_amg, bicgstab_amg)")
    target_sources(isph2_core PRIVATE pressure/hypre_solver.cpp)
    target_include_directories(isph2_core SYSTEM PRIVATE ${HYPRE_INCLUDE_DIR})
    target_link_libraries(isph2_core PRIVATE ${HYPRE_LIBRARY} MPI::MPI_CXX)
    # PUBLIC: the tests and the CLI ask whether the AMG solvers exist.
    target_compile_definitions(isph2_core PUBLIC ISPH2_HAVE_HYPRE=1)
  else()
    message(STATUS "isph2_core: hypre or MPI not found: no gmres_amg / bicgstab_amg "
                   "(apt-get install libhypre-dev)")
  endif()
endif()

# HDF5 (H5Part) and CSV output: its own library so the numerical core needs no HDF5.
add_subdirectory(io)
# The isph2 command line.
add_subdirectory(app)

add_executable(isph2_core_tests
  main.cpp
  test_kernels.cpp
  test_neighbours.cpp
  test_neighbour_cache.cpp
  test_noise_damping.cpp
  test_operators_exact.cpp
  test_convergence.cpp
  test_free_surface.cpp
  test_fallbacks.cpp
  test_solver.cpp
  test_solver_guards.cpp
  test_amg_solver.cpp
  test_piston.cpp
  test_wave_gauges.cpp
  test_step_checks.cpp
  test_time_step.cpp
  test_projection.cpp
  test_sbp_kernel.cpp
  test_step_map.cpp
  test_wall_extrapolation.cpp
  test_surface_pressure.cpp
)
target_link_libraries(isph2_core_tests PRIVATE isph2_core Catch2::Catch2)
isph2_set_warnings(isph2_core_tests)
catch_discover_tests(isph2_core_tests TEST_PREFIX "core: " EXTRA_ARGS -w NoTests)

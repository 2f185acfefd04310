# Long validation runs (label "validation"; scripts/test.sh excludes them). Run with
#   cd build && ctest -L validation --output-on-failure
set(check ${CMAKE_CURRENT_SOURCE_DIR}/check_observables.py)
set(isph2_exe $<TARGET_FILE:isph2>)
set(cases ${PROJECT_SOURCE_DIR}/cases)
set(out ${CMAKE_CURRENT_BINARY_DIR})
foreach(scheme isph2 conventional)
  add_test(NAME validation_hydrostatic_${scheme}
           COMMAND /usr/bin/python3 ${check} ${isph2_exe} ${cases}/hydrostatic.toml
                   ${out}/hydrostatic_${scheme} hydrostatic --scheme ${scheme})
  add_test(NAME validation_martin_moyce_${scheme}
           COMMAND /usr/bin/python3 ${check} ${isph2_exe} ${cases}/dam_break_mm2.toml
                   ${out}/mm2_${scheme} martin_moyce --scheme ${scheme})
  add_test(NAME validation_taylor_green_${scheme}
           COMMAND /usr/bin/python3 ${check} ${isph2_exe} ${cases}/taylor_green.toml
                   ${out}/tg_${scheme} taylor_green --scheme ${scheme})
endforeach()
# Issue 15's acceptance for disordered still water (disorder 0.25 dx, to t = 10 s, without and
# with shifting): total energy never above its first value (1e-5), kinetic energy never above
# twice its first-0.2 s peak, the water line within 1 mm in every frame, no particle leaving.
# Both FAIL with today's default (without shifting: CFL at 2.149 s; with it: kinetic energy
# 3.77x, water line 5.4 mm down; measured 2026-12-25, docs/projection_stability.md): the target
# a fix of the projection must meet, not a regression check.
foreach(shifting false true)
  add_test(NAME validation_still_water_disordered_shifting_${shifting}
           COMMAND /usr/bin/python3 ${check} ${isph2_exe} ${cases}/hydrostatic.toml
                   ${out}/still_water_shifting_${shifting} still_water --until 10
                   --set initial.disorder=0.25 --set scheme.shifting.enabled=${shifting})
  set_tests_properties(validation_still_water_disordered_shifting_${shifting}
                       PROPERTIES LABELS validation TIMEOUT 7200)
endforeach()
# The same bounds with the two options that meet them together (2026-12-25,
# docs/projection_stability.md "2026-12-25 (2)": the extrapolated surface pressure and the
# shifting's 0.1 m/s speed floor; neither is a default).
add_test(NAME validation_still_water_disordered_shifting_extrapolated_floor
         COMMAND /usr/bin/python3 ${check} ${isph2_exe} ${cases}/hydrostatic.toml
                 ${out}/still_water_extrapolated_floor still_water --until 10
                 --set initial.disorder=0.25 --set scheme.shifting.enabled=true
                 --set scheme.shifting.reference_speed=0.1
                 --set scheme.surface_pressure=extrapolated)
set_tests_properties(validation_still_water_disordered_shifting_extrapolated_floor
                     PROPERTIES LABELS validation TIMEOUT 7200)
# The paper's rotating square at dx = 5 mm to t = 3 s with the settings that get there (dt
# 1e-3 s and shifting, the case file's header; about 10 min on 2 threads): kinetic energy
# within 1 % and at most 2 % of the particles detached from the surface at any step.
add_test(NAME validation_rotating_square_isph2
         COMMAND /usr/bin/python3 ${check} ${isph2_exe} ${cases}/rotating_square.toml
                 ${out}/rotating_square_isph2 rotating_square --set time.dt=1e-3
                 --set scheme.shifting.enabled=true)
set_tests_properties(validation_rotating_square_isph2 PROPERTIES LABELS validation TIMEOUT 7200)
# Fast (in CI): the same case at dx = 5 cm (400 particles) and dt 1e-3 s to t = 1 s, about a
# second (10 s with the sanitizers). Its surface must stay together: det L threshold 0.6 gives
# at most 16 detached particles (4 %) and a kinetic energy drift of 1.4 %; 0.8 peels rows off
# the sides (100 detached, 25 %, by 1 s; with the case's dt 1e-4 s: 4 % and 26 %).
add_test(NAME rotating_square_coarse_surface
         COMMAND /usr/bin/python3 ${check} ${isph2_exe} ${cases}/rotating_square.toml
                 ${out}/rotating_square_coarse rotating_square --set resolution.dx=0.05
                 --set time.dt=1e-3 --until 1.0 --ke-tolerance 0.03 --detached-fraction 0.10)
# One thread: ctest -j2 runs another test beside it, and spinning OpenMP threads would fight.
set_tests_properties(rotating_square_coarse_surface PROPERTIES TIMEOUT 300
                     ENVIRONMENT OMP_NUM_THREADS=1)
set_tests_properties(
  validation_hydrostatic_isph2 validation_hydrostatic_conventional
  validation_martin_moyce_isph2 validation_martin_moyce_conventional
  validation_taylor_green_isph2 validation_taylor_green_conventional
  PROPERTIES LABELS validation TIMEOUT 3600)

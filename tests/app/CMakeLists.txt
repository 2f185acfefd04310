# The isph2 command: help, info, exit codes and the outputs of a short coarse run.
# Names have no spaces: with the project's CMake policy level (3.16, CMP0110 OLD) add_test
# cannot run tests whose names contain spaces.
set(cases ${PROJECT_SOURCE_DIR}/cases)
set(check ${CMAKE_COMMAND} -DISPH2=$<TARGET_FILE:isph2>)
set(script -P ${CMAKE_CURRENT_SOURCE_DIR}/check_command.cmake)
set(out ${CMAKE_CURRENT_BINARY_DIR}/out)

add_test(NAME app:help COMMAND $<TARGET_FILE:isph2> --help)
set_tests_properties(app:help PROPERTIES PASS_REGULAR_EXPRESSION "run.*info")
add_test(NAME app:version COMMAND $<TARGET_FILE:isph2> --version)
set_tests_properties(app:version PROPERTIES
                     PASS_REGULAR_EXPRESSION "isph2 ${PROJECT_VERSION}")
foreach(sub run info)
  add_test(NAME app:${sub}_help COMMAND $<TARGET_FILE:isph2> ${sub} --help)
  set_tests_properties(app:${sub}_help PROPERTIES
                       PASS_REGULAR_EXPRESSION "--scheme.*--set")
endforeach()

add_test(NAME app:info_dam_break COMMAND $<TARGET_FILE:isph2> info ${cases}/dam_break.toml)
set_tests_properties(app:info_dam_break PROPERTIES
                     PASS_REGULAR_EXPRESSION "fluid 6400.*CFL.*viscous.*gravity.*memory")
add_test(NAME app:info_until COMMAND $<TARGET_FILE:isph2> info ${cases}/dam_break.toml --until 0.5)
set_tests_properties(app:info_until PROPERTIES PASS_REGULAR_EXPRESSION "1000 steps to t = 0.5 s")
# The noise damping's own limit and the substeps it costs: biharmonic, lambda 4, on the
# rotating square's initial lattice (spectral bound mu = 8.99): 2 / (4 mu^2) = 6.19 ms, so 4
# substeps at dt 2e-2 s.
add_test(NAME app:info_noise_damping_substeps
         COMMAND $<TARGET_FILE:isph2> info ${cases}/rotating_square.toml --set time.dt=2e-2
                 --set scheme.noise_damping=4 --set scheme.noise_damping_form=biharmonic)
set_tests_properties(app:info_noise_damping_substeps PROPERTIES PASS_REGULAR_EXPRESSION
                     "noise +0.00619 s +\\(biharmonic noise damping[^\n]*mu = 8.99[^\n]*, 4 at dt 0.02 s\\)")

add_test(NAME app:bad_case_file_exit_2
         COMMAND ${check} "-DARGS=info|${CMAKE_CURRENT_SOURCE_DIR}/data/bad_unknown_key.toml"
                 -DEXPECT_CODE=2
                 "-DEXPECT_STDERR=isph2: error: .*bad_unknown_key.toml: resolution.spacing = 0.02: unknown key"
                 ${script})
add_test(NAME app:bad_set_exit_2
         COMMAND ${check} "-DARGS=run|${cases}/hydrostatic.toml|--set|resolution.dx=-0.05|--out|${out}/bad_set"
                 -DEXPECT_CODE=2 "-DEXPECT_STDERR=hydrostatic.toml: resolution.dx = -0.05: must be positive"
                 ${script})
add_test(NAME app:analyse_adaptive_dt_exit_2
         COMMAND ${check} "-DARGS=analyse|${cases}/hydrostatic.toml|--set|time.dt=\"adaptive\""
                 -DEXPECT_CODE=2
                 "-DEXPECT_STDERR=hydrostatic.toml: time.dt = .adaptive.: isph2 analyse studies steps of one fixed dt"
                 ${script})
# A representative subset of the bad-input table (tests/cases/test_bad_inputs.cpp) through
# the command: both subcommands exit 2 with "file: key = value: why" (or file:line:column).
set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(bad_inputs
    "nan_dt|${data}/bad_nan_dt.toml|bad_nan_dt.toml: time.dt = nan: must be positive"
    "overlap|${data}/bad_overlap.toml|bad_overlap.toml: geometry.fluid.1. = .*overlaps geometry.fluid.0."
    "outside_tank|${data}/bad_outside_tank.toml|bad_outside_tank.toml: geometry.fluid.0. = .*0.9.*outside the tank"
    "not_utf8|${data}/bad_not_utf8.toml|bad_not_utf8.toml:3:12: not UTF-8 text .byte 0xe9. in the line of key 'name'"
    "empty|${data}/empty.toml|empty.toml: the case file is empty"
    "truncated|${data}/truncated.toml|truncated.toml:4:13: TOML syntax error"
    "directory|${data}|data: is a directory"
    "missing|${data}/no_such_case.toml|no_such_case.toml: cannot open the case file")
foreach(row IN LISTS bad_inputs)
  string(REPLACE "|" ";" fields "${row}")
  list(GET fields 0 label)
  list(GET fields 1 file)
  list(GET fields 2 regex)
  foreach(sub run info)
    add_test(NAME app:bad_input_${label}_${sub}_exit_2
             COMMAND ${check} "-DARGS=${sub}|${file}|--set|time.end=0.01" -DEXPECT_CODE=2
                     "-DEXPECT_STDERR=isph2: error: .*${regex}" ${script})
  endforeach()
endforeach()

add_test(NAME app:bad_command_line_exit_2
         COMMAND ${check} "-DARGS=run|--until" -DEXPECT_CODE=2 ${script})

# The quadratic projection with the dam break's clamped pressure: before its clamps acted on
# the combined pressure p - p', the second solve answered the clamp's own residual and a
# particle left over the left wall at t = 0.3855 s (measured); it runs to 0.45 s now.
add_test(NAME app:run_dam_break_2cm_quadratic_projection_with_clamp
         COMMAND ${check}
                 "-DARGS=run|${cases}/dam_break.toml|--set|resolution.dx=0.02|--set|scheme.projection=quadratic|--until|0.45|--out|${out}/dam_break_quadratic"
                 -DEXPECT_CODE=0 -DOUT_DIR=${out}/dam_break_quadratic
                 "-DEXPECT_FILES=diagnostics.csv" ${script})

foreach(scheme isph2 conventional)
  add_test(NAME app:run_hydrostatic_coarse_${scheme}
           COMMAND ${check}
                   "-DARGS=run|${cases}/hydrostatic.toml|--scheme|${scheme}|--set|resolution.dx=0.05|--until|0.05|--out|${out}/hydrostatic_${scheme}"
                   -DEXPECT_CODE=0 -DOUT_DIR=${out}/hydrostatic_${scheme}
                   "-DEXPECT_FILES=case.toml|diagnostics.csv|observables.csv|particles.h5"
                   ${script})
endforeach()

# An impossible CFL coefficient makes the first step fail: exit 3, the check named and the
# last good state written.
add_test(NAME app:numerical_failure_exit_3
         COMMAND ${check}
                 "-DARGS=run|${cases}/dam_break_mm2.toml|--set|resolution.dx=0.04|--set|time.cfl=1e-9|--out|${out}/failure"
                 -DEXPECT_CODE=3 -DOUT_DIR=${out}/failure
                 "-DEXPECT_STDERR=numerical failure \\(CFL\\) at step 1.*particle.*last good state"
                 "-DEXPECT_FILES=case.toml|particles.h5" ${script})

# ---- checkpoints and restart -------------------------------------------------------------
add_executable(isph2_checkpoint_tool checkpoint_tool.cpp)
target_link_libraries(isph2_checkpoint_tool PRIVATE isph2_io)
isph2_set_warnings(isph2_checkpoint_tool)

# Restart bit-identity (both schemes), SIGKILL during checkpoint writes, SIGTERM/SIGINT, and
# changed-case refusal: tests/app/restart_test.py on the Martin & Moyce case at dx = 2 cm
# (638 particles, seconds per test).
set(restart_test /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/restart_test.py
    $<TARGET_FILE:isph2> $<TARGET_FILE:isph2_checkpoint_tool> ${cases}/dam_break_mm2.toml)
add_test(NAME app:restart_bit_identical_isph2
         COMMAND ${restart_test} ${out}/restart_isph2 identity --scheme isph2)
add_test(NAME app:restart_bit_identical_conventional
         COMMAND ${restart_test} ${out}/restart_conventional identity --scheme conventional)
# An adaptive dt is part of the state (its growth continues from the checkpoint's dt).
add_test(NAME app:restart_bit_identical_adaptive
         COMMAND ${restart_test} ${out}/restart_adaptive identity --set time.dt=adaptive)
add_test(NAME app:checkpoint_survives_sigkill COMMAND ${restart_test} ${out}/restart_kill sigkill)
add_test(NAME app:sigterm_sigint_write_checkpoint
         COMMAND ${restart_test} ${out}/restart_signals signals)
add_test(NAME app:restart_changed_case_refused
         COMMAND ${restart_test} ${out}/restart_changed changed)
set_tests_properties(app:restart_bit_identical_isph2 app:restart_bit_identical_conventional
                     app:restart_bit_identical_adaptive
                     app:checkpoint_survives_sigkill app:sigterm_sigint_write_checkpoint
                     app:restart_changed_case_refused PROPERTIES TIMEOUT 300)

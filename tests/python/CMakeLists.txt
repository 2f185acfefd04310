# Python tests: scripts run by pvpython, pvbatch and /usr/bin/python3 through the launchers
# in build/bin, which set PYTHONPATH and the plugin path (nothing else is needed).
# Test names with spaces need CMP0110 (CMake 3.19); the project's minimum is older.
if(POLICY CMP0110)
  cmake_policy(SET CMP0110 NEW)
endif()
set(_launch "${ISPH2_LAUNCHER_DIR}")
set(_here "${CMAKE_CURRENT_SOURCE_DIR}")
set(_out "${CMAKE_CURRENT_BINARY_DIR}/out")

add_test(NAME "python: import isph2 (pvpython)"
         COMMAND "${_launch}/isph2-pvpython" "${_here}/test_import.py")
add_test(NAME "python: import isph2 (pvbatch)"
         COMMAND "${_launch}/isph2-pvbatch" "${_here}/test_import.py")
add_test(NAME "python: import isph2 (python3)"
         COMMAND "${_launch}/isph2-python" "${_here}/test_import.py")
# The case-loader's bad-input table (tests/cases/bad_inputs.txt) through import isph2.
add_test(NAME "python: every case-loader bad input is a VTK error (pvpython)"
         COMMAND "${_launch}/isph2-pvpython" "${_here}/test_bad_case_inputs.py"
                 "${PROJECT_SOURCE_DIR}/tests/cases/bad_inputs.txt"
                 "${PROJECT_SOURCE_DIR}/cases/hydrostatic.toml" "${_out}/bad_case_inputs")
# scripts/isolated_particles.py (the surge tip's spray count) on a run whose answer is known.
add_test(NAME "python: isolated-particle count of a lattice tank at rest"
         COMMAND "${_launch}/isph2-python" "${_here}/test_isolated_particles.py"
                 "${_launch}/isph2" "${PROJECT_SOURCE_DIR}/scripts/isolated_particles.py"
                 "${PROJECT_SOURCE_DIR}/cases/hydrostatic.toml" "${_out}/isolated_particles")
add_test(NAME "python: XML defaults match C++ defaults"
         COMMAND "${_launch}/isph2-python" "${_here}/test_xml_defaults.py")

if(ISPH2_BUILD_PARAVIEW_PLUGIN)
  add_test(NAME "python: plugin proxies in paraview.simple"
           COMMAND "${_launch}/isph2-pvpython" "${_here}/test_plugin.py")
  # LoadPlugin itself, without the launcher's PV_PLUGIN_PATH preloading.
  find_program(ISPH2_XVFB_RUN xvfb-run)
  if(ISPH2_XVFB_RUN)
    add_test(NAME "python: LoadPlugin without preloading (pvbatch)"
             COMMAND "${ISPH2_XVFB_RUN}" -a env -u PV_PLUGIN_PATH
                     "PYTHONPATH=${ISPH2_PYTHON_DIR}" "${ISPH2_PVBATCH}"
                     "${_here}/test_plugin.py")
    # Two `xvfb-run -a` started at once can pick the same display number.
    set_tests_properties("python: LoadPlugin without preloading (pvbatch)"
                         PROPERTIES RESOURCE_LOCK xvfb)
  endif()
  add_test(NAME "python: detector SaveData inline-binary vtp reads back"
           COMMAND "${_launch}/isph2-pvbatch" "${_here}/test_save_data.py" "${_out}")

  # The main job on a small particle set, then a check of what it wrote.
  add_test(NAME "python: main job detect_free_surface.py"
           COMMAND "${_launch}/isph2-pvbatch"
                   "${PROJECT_SOURCE_DIR}/pvpython/detect_free_surface.py"
                   --shape holed-square --dx 0.05 --out "${_out}" --name main_job
                   --resolution 640 480)
  set_tests_properties("python: main job detect_free_surface.py"
                       PROPERTIES FIXTURES_SETUP main_job)
  add_test(NAME "python: main job output files and PNG not blank"
           COMMAND "${_launch}/isph2-python" "${_here}/check_image.py"
                   "${_out}/main_job.vtp" "${_out}/main_job.png")
  set_tests_properties("python: main job output files and PNG not blank"
                       PROPERTIES FIXTURES_REQUIRED main_job)
  add_test(NAME "python: detect_free_surface.py --help"
           COMMAND "${_launch}/isph2-pvpython"
                   "${PROJECT_SOURCE_DIR}/pvpython/detect_free_surface.py" --help)
  set_tests_properties("python: detect_free_surface.py --help"
                       PROPERTIES PASS_REGULAR_EXPRESSION "--shape")
endif()
set_tests_properties("python: import isph2 (pvbatch)" PROPERTIES TIMEOUT 120)

# The pvpython pipeline scripts on the hydrostatic tank at dx = 5 cm (156 particles), then a
# check of what they wrote.
# A numerical failure through the VTK layer says what the command line says.
add_test(NAME "python: ISPH2Step failure message equals the command line's"
         COMMAND "${_launch}/isph2-python" "${_here}/test_failure_message.py"
                 "$<TARGET_FILE:isph2>" "${PROJECT_SOURCE_DIR}/cases/dam_break.toml"
                 "${_out}/failure_cli")

if(ISPH2_BUILD_PARAVIEW_PLUGIN)
  set(_pv "${PROJECT_SOURCE_DIR}/pvpython")
  set(_small hydrostatic --dx 0.05 --interval 0.05)
  add_test(NAME "python: run_case.py writes a .vtp series"
           COMMAND "${_launch}/isph2-pvpython" "${_pv}/run_case.py" ${_small} --until 0.1
                   --out "${_out}/pipeline/run_vtp")
  add_test(NAME "python: run_case.py writes an H5Part file"
           COMMAND "${_launch}/isph2-pvpython" "${_pv}/run_case.py" ${_small} --until 0.1
                   --format h5part --out "${_out}/pipeline/run_h5part")
  add_test(NAME "python: extract_observables.py with stock filters"
           COMMAND "${_launch}/isph2-pvpython" "${_pv}/extract_observables.py" ${_small}
                   --until 0.2 --probe 0.25 0.15 --csv "${_out}/pipeline/observables_pv.csv")
  set_tests_properties("python: run_case.py writes a .vtp series"
                       "python: run_case.py writes an H5Part file"
                       "python: extract_observables.py with stock filters"
                       PROPERTIES FIXTURES_SETUP pipeline_scripts)
  add_test(NAME "python: pipeline script outputs read back"
           COMMAND "${_launch}/isph2-pvpython" "${_here}/check_pipeline_outputs.py"
                   "${_out}/pipeline")
  set_tests_properties("python: pipeline script outputs read back"
                       PROPERTIES FIXTURES_REQUIRED pipeline_scripts)
  add_test(NAME "python: state proxies ISPH2Source, ISPH2Step, ISPH2PressureVisualiser"
           COMMAND "${_launch}/isph2-pvpython" "${_here}/test_state_proxies.py")
  # The overhead measurement itself, on a tiny run (the real one: see its docstring).
  add_test(NAME "python: measure_overhead.py runs"
           COMMAND "${_launch}/isph2-pvpython" "${_pv}/measure_overhead.py"
                   --isph2 "$<TARGET_FILE:isph2>" --dx 0.05 --until 0.05 --repeat 1)
  set_tests_properties("python: measure_overhead.py runs" PROPERTIES
                       PASS_REGULAR_EXPRESSION "bytes per particle")
  # The animation scene drives the step forwards, then back through the cache.
  add_test(NAME "python: animate_case.py steps through time with the animation scene"
           COMMAND "${_launch}/isph2-pvbatch" "${_pv}/animate_case.py" ${_small} --until 0.1
                   --back --png "${_out}/pipeline/frames" --resolution 320 240)
  set_tests_properties("python: animate_case.py steps through time with the animation scene"
                       PROPERTIES PASS_REGULAR_EXPRESSION
                       "frame t = 0 +simulated 0 +steps 100 +cache hits 3")
  add_test(NAME "python: run_case.py reports a bad case with exit code 2"
           COMMAND "${_launch}/isph2-pvpython" "${_pv}/run_case.py" hydrostatic
                   --set resolution.nope=1 --out "${_out}/pipeline/bad")
  set_tests_properties("python: run_case.py reports a bad case with exit code 2"
                       PROPERTIES WILL_FAIL TRUE)
  foreach(_script run_case animate_case extract_observables measure_overhead)
    add_test(NAME "python: ${_script}.py --help"
             COMMAND "${_launch}/isph2-pvpython" "${_pv}/${_script}.py" --help)
    set_tests_properties("python: ${_script}.py --help"
                         PROPERTIES PASS_REGULAR_EXPRESSION "--dx")
  endforeach()
endif()

# Observables plots (Debian's matplotlib, no ParaView): on two short hydrostatic runs.
add_test(NAME "python: plot_observables.py --help"
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/pvpython/plot_observables.py --help)
add_test(NAME "python: plot_observables.py plots two runs"
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/python/test_plot_observables.py
                 $<TARGET_FILE:isph2> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/plots)

# The main job's page (scripts/main_job.py --tiny, pvpython/report.py): written with every
# plot from tiny runs; an error naming the file for a missing reference, naming the plot for
# an empty one.
add_test(NAME "python: main job report on tiny runs, missing reference and empty plot fail"
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/python/test_report.py
                 $<TARGET_FILE_DIR:isph2> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/report)
set_tests_properties("python: main job report on tiny runs, missing reference and empty plot fail"
                     PROPERTIES TIMEOUT 300)

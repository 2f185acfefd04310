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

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
set_tests_properties(
  validation_hydrostatic_isph2 validation_hydrostatic_conventional
  validation_martin_moyce_isph2 validation_martin_moyce_conventional
  validation_taylor_green_isph2 validation_taylor_green_conventional
  PROPERTIES LABELS validation TIMEOUT 3600)

# build/bin/isph2-pvpython, isph2-pvbatch, isph2-python: the tools with PYTHONPATH,
# PV_PLUGIN_PATH and ISPH2_PLUGIN set for this build tree. pvpython and pvbatch also get a
# renderer without X when DISPLAY is unset: OSMesa (ISPH2_RENDERING_LIBRARY_FILE, preloaded)
# or Xvfb; ISPH2_RENDER=auto|osmesa|xvfb|x chooses (see launcher.sh.in).
if(NOT DEFINED ISPH2_RENDERING_LIBRARY_FILE)
  set(ISPH2_RENDERING_LIBRARY_FILE "")
endif()
find_program(ISPH2_PVPYTHON pvpython REQUIRED)
find_program(ISPH2_PVBATCH pvbatch REQUIRED)
# Debian's python3, which sees ParaView's vtkmodules (the pyenv python on PATH does not).
find_program(ISPH2_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)

function(isph2_add_launcher name tool needs_x)
  set(ISPH2_LAUNCH_TOOL "${tool}")
  set(ISPH2_LAUNCH_NEEDS_X "${needs_x}")
  configure_file(launcher.sh.in "${CMAKE_CURRENT_BINARY_DIR}/${name}" @ONLY)
  file(COPY "${CMAKE_CURRENT_BINARY_DIR}/${name}" DESTINATION "${CMAKE_BINARY_DIR}/bin"
       FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                        WORLD_READ WORLD_EXECUTE)
endfunction()

isph2_add_launcher(isph2-pvpython "${ISPH2_PVPYTHON}" 1)
isph2_add_launcher(isph2-pvbatch "${ISPH2_PVBATCH}" 1)
isph2_add_launcher(isph2-python "${ISPH2_SYSTEM_PYTHON}" 0)
set(ISPH2_LAUNCHER_DIR "${CMAKE_BINARY_DIR}/bin" CACHE INTERNAL "")

# The isph2 command line: run and info on a case file.
find_package(CLI11 REQUIRED)

add_executable(isph2
  main.cpp
  run_command.cpp
  info_command.cpp
  analyse_command.cpp
  analyse_growth.cpp
  progress.cpp
  run_outputs.cpp
  restart.cpp
)
target_link_libraries(isph2 PRIVATE isph2_core isph2_io CLI11::CLI11)
target_compile_definitions(isph2 PRIVATE ISPH2_VERSION="${PROJECT_VERSION}")
set_target_properties(isph2 PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
isph2_set_warnings(isph2)

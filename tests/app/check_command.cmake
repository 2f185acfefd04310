# Runs the isph2 command and checks its exit code exactly, optionally its stderr and the
# files it writes. ctest's WILL_FAIL would accept any non-zero code; exit codes are part of
# the command's contract (2 bad input, 3 numerical failure), so they are compared exactly.
#   -DISPH2=<exe> -DARGS=<arguments separated by |> -DEXPECT_CODE=<n>
#   [-DEXPECT_STDERR=<regex>] [-DOUT_DIR=<dir, removed first>] [-DEXPECT_FILES=<names|...>]
string(REPLACE "|" ";" args "${ARGS}")
if(OUT_DIR)
  file(REMOVE_RECURSE "${OUT_DIR}")
endif()
execute_process(COMMAND "${ISPH2}" ${args}
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "isph2 ${args}\n-- stdout:\n${out}\n-- stderr:\n${err}")
if(NOT code STREQUAL "${EXPECT_CODE}")
  message(FATAL_ERROR "exit code ${code}, expected ${EXPECT_CODE}")
endif()
if(DEFINED EXPECT_STDERR AND NOT err MATCHES "${EXPECT_STDERR}")
  message(FATAL_ERROR "stderr does not match '${EXPECT_STDERR}'")
endif()
if(EXPECT_FILES)
  string(REPLACE "|" ";" files "${EXPECT_FILES}")
  foreach(f IN LISTS files)
    if(NOT EXISTS "${OUT_DIR}/${f}")
      message(FATAL_ERROR "missing output ${OUT_DIR}/${f}")
    endif()
    file(SIZE "${OUT_DIR}/${f}" size)
    if(size EQUAL 0)
      message(FATAL_ERROR "empty output ${OUT_DIR}/${f}")
    endif()
  endforeach()
endif()

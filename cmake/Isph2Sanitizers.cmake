# Sanitizer builds, for every target of the project (set before add_subdirectory(src)):
#   ISPH2_SANITIZE=ON  AddressSanitizer + UndefinedBehaviorSanitizer (gcc or clang); any
#                      undefined behaviour aborts (-fno-sanitize-recover), so a test fails on
#                      it instead of printing a warning nobody reads. scripts/sanitize.sh.
#   ISPH2_FUZZ=ON      clang only: the same sanitizers plus libFuzzer's coverage
#                      instrumentation (fuzzer-no-link); fuzz/ links the fuzzer itself.
#                      scripts/fuzz.sh.
option(ISPH2_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ISPH2_FUZZ "Build the libFuzzer harnesses in fuzz/ (needs clang)" OFF)

set(isph2_sanitizers "address,undefined")
if(ISPH2_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ISPH2_FUZZ needs clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++; "
                        "the compiler is ${CMAKE_CXX_COMPILER_ID}")
  endif()
  set(isph2_sanitizers "fuzzer-no-link,address,undefined")
endif()
if(ISPH2_SANITIZE OR ISPH2_FUZZ)
  add_compile_options(-fsanitize=${isph2_sanitizers} -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

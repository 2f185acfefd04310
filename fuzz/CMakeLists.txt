# libFuzzer harnesses (ISPH2_FUZZ=ON, clang). Run them with scripts/fuzz.sh.
add_executable(isph2_fuzz_case_loader fuzz_case_loader.cpp)
target_link_libraries(isph2_fuzz_case_loader PRIVATE isph2_core)
target_link_options(isph2_fuzz_case_loader PRIVATE -fsanitize=fuzzer)
set_target_properties(isph2_fuzz_case_loader PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                        ${CMAKE_BINARY_DIR}/bin)
isph2_set_warnings(isph2_fuzz_case_loader)

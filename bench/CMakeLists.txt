# Benchmarks print their figures; they are not tests. Run: build/bench/isph2_bench_operators
add_executable(isph2_bench_operators bench_operators.cpp)
target_link_libraries(isph2_bench_operators PRIVATE isph2_core)
isph2_set_warnings(isph2_bench_operators)
# How far one particle's displacement reaches into the compatible kernel (prints a table).
add_executable(isph2_bench_kernel_sensitivity kernel_sensitivity.cpp)
target_link_libraries(isph2_bench_kernel_sensitivity PRIVATE isph2_core)
isph2_set_warnings(isph2_bench_kernel_sensitivity)
# The memory-bandwidth reference of bench/bandwidth.py: a STREAM-like triad, 1 and 2 threads.
add_executable(isph2_bench_stream_triad stream_triad.cpp)
target_link_libraries(isph2_bench_stream_triad PRIVATE OpenMP::OpenMP_CXX)
isph2_set_warnings(isph2_bench_stream_triad)
# Particles, neighbour pairs and PPE non-zeros of a checkpoint (the sizes bandwidth.py needs).
add_executable(isph2_bench_layout_counts layout_counts.cpp)
target_link_libraries(isph2_bench_layout_counts PRIVATE isph2_io)
isph2_set_warnings(isph2_bench_layout_counts)

# Smoke test of the trade study (bench/trade_study.py --quick on the smallest problem: the
# operator table and two short hydrostatic runs, a few seconds): the script drives both
# executables, parses their outputs and draws the plots; it fails on a run that exits with
# anything but 0 or 3 (a bad --set is exit 2) and on missing figures.
if(BUILD_TESTING)
  add_test(NAME bench:trade_study_quick
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/trade_study.py --quick
                   --only operators hydrostatic --variants isph2 --smoke
                   --bin $<TARGET_FILE:isph2>
                   --bench-operators $<TARGET_FILE:isph2_bench_operators>
                   --out ${CMAKE_CURRENT_BINARY_DIR}/trade_study_smoke)
endif()

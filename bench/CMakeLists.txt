# Benchmarks print their figures; they are not tests. Run: build/bench/isph2_bench_operators
add_executable(isph2_bench_operators bench_operators.cpp)
target_link_libraries(isph2_bench_operators PRIVATE isph2_core)
isph2_set_warnings(isph2_bench_operators)

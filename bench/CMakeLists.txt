find_package(benchmark REQUIRED)
add_executable(cmdp_bench bench_simulator.cpp bench_assignment.cpp)
target_link_libraries(cmdp_bench PRIVATE cmdp::cmdp benchmark::benchmark benchmark::benchmark_main)
target_compile_options(cmdp_bench PRIVATE -Wall -Wextra -Wpedantic)

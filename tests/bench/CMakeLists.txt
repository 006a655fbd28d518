# Benchmarks (Google Benchmark): speed claims live here, never in unit tests.
find_package(benchmark REQUIRED)
add_executable(eomc_bench bench_routes.cpp)
target_link_libraries(eomc_bench PRIVATE eomc_generator benchmark::benchmark)
target_compile_definitions(eomc_bench PRIVATE EOMC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

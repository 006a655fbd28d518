# Benchmarks (Google Benchmark): speed claims live here, never in unit tests.
find_package(benchmark REQUIRED)
add_executable(eomc_bench bench_routes.cpp bench_studies.cpp)
target_link_libraries(eomc_bench PRIVATE eomc_generator benchmark::benchmark)
target_compile_definitions(eomc_bench PRIVATE EOMC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" EOMC_BINARY="$<TARGET_FILE:eomc>")
add_dependencies(eomc_bench eomc)  # the whole-process tractor check runs the command
add_executable(eomc_bench_runtime bench_runtime.cpp)
target_link_libraries(eomc_bench_runtime PRIVATE eomc_generator eomc_model_tractor benchmark::benchmark)
target_compile_definitions(eomc_bench_runtime PRIVATE EOMC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(eomc_bench_frequency bench_frequency.cpp)
target_link_libraries(eomc_bench_frequency PRIVATE eomc_generator benchmark::benchmark)
target_compile_definitions(eomc_bench_frequency PRIVATE EOMC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

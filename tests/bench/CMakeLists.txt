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
add_executable(eomc_bench_nonlinear bench_nonlinear.cpp)
target_link_libraries(eomc_bench_nonlinear PRIVATE eomc_runtime benchmark::benchmark)
target_include_directories(eomc_bench_nonlinear PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)

# The large-motion rhs (n-link pendulum on a cart) against MuJoCo and Simbody where they are
# installed (libmujoco-dev, libsimbody-dev: optional, benchmark only); without them the eomc
# cases run alone.
add_executable(eomc_bench_multibody bench_multibody.cpp)
target_link_libraries(eomc_bench_multibody PRIVATE eomc_analysis benchmark::benchmark)
target_include_directories(eomc_bench_multibody PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(eomc_bench_multibody PRIVATE EOMC_BENCH_CACHE="${CMAKE_CURRENT_BINARY_DIR}/multibody-cache")
# MuJoCo's own package config names a Qhull include directory that Debian does not ship: the
# header and library found directly.
find_path(EOMC_MUJOCO_INCLUDE mujoco/mujoco.h)
find_library(EOMC_MUJOCO_LIBRARY mujoco)
if(EOMC_MUJOCO_INCLUDE AND EOMC_MUJOCO_LIBRARY)
  target_link_libraries(eomc_bench_multibody PRIVATE ${EOMC_MUJOCO_LIBRARY})
  target_include_directories(eomc_bench_multibody SYSTEM PRIVATE ${EOMC_MUJOCO_INCLUDE})
  target_compile_definitions(eomc_bench_multibody PRIVATE EOMC_BENCH_MUJOCO=1)
endif()
find_package(Simbody CONFIG QUIET)
if(Simbody_FOUND)
  add_library(eomc_bench_simbody STATIC bench_multibody_simbody.cpp)
  set_target_properties(eomc_bench_simbody PROPERTIES CXX_STANDARD 17)
  # Debian's Simbody was built without NDEBUG, and its inline State code has another layout
  # with it (realizeTopology crashes): that unit keeps the library's setting.
  target_compile_options(eomc_bench_simbody PRIVATE -UNDEBUG)
  target_include_directories(eomc_bench_simbody SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
  target_link_libraries(eomc_bench_simbody PUBLIC ${Simbody_LIBRARIES})
  target_link_libraries(eomc_bench_multibody PRIVATE eomc_bench_simbody)
  target_compile_definitions(eomc_bench_multibody PRIVATE EOMC_BENCH_SIMBODY=1)
endif()

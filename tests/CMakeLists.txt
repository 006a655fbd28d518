# eomc tests: GoogleTest suites run by CTest.
find_package(GTest REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
include(GoogleTest)

add_executable(eomc_tests
  test_loader_errors.cpp
  test_small_models.cpp
  test_tractor.cpp
  test_printers.cpp
  test_route_check.cpp
  test_integrators.cpp
  test_dormand_prince.cpp
  test_svg_plot.cpp
  test_simulate.cpp
  test_emit.cpp
  test_modes.cpp
  test_shuttle.cpp
  test_tram.cpp
  test_conditions.cpp
  test_sweep.cpp
  test_study.cpp
  test_frequency_response.cpp
  test_force_laws.cpp
  test_hardening.cpp
  test_output_safety.cpp
  test_nonlinear_simulation.cpp
  test_section_stress.cpp
  test_fast_paths.cpp
  test_generated_models.cpp
  model/test_expansion_limits.cpp
  model/test_force_law_validation.cpp)
# Tests in per-stage folders (tests/model/...) include the shared helpers as "test_helpers.hpp".
target_include_directories(eomc_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(eomc_tests PRIVATE eomc_generator eomc_runtime eomc_model_tractor GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(eomc_tests PRIVATE
  EOMC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  EOMC_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(eomc_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
add_subdirectory(bench)

# Sweeps and studies under MPI (when eomc was built with it): the same bytes on two ranks.
if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
  add_test(NAME mpi.SameBytesOnTwoRanks
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi/same_bytes_on_two_ranks.sh ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:eomc>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/mpi_scratch)
  set_tests_properties(mpi.SameBytesOnTwoRanks PROPERTIES TIMEOUT 300
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
endif()

# eomc outside this tree: installed into a temporary prefix, used by examples/consumer through
# find_package(eomc) alone (about 30 s: it emits and compiles the tractor's solver); the .deb.
set(eomc_test_python "")
if(EOMC_PYTHON)
  set(eomc_test_python ${Python_EXECUTABLE})
endif()
add_test(NAME install_consumer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:tractor_bump> ${eomc_test_python})
set_tests_properties(install_consumer PROPERTIES TIMEOUT 600 RESOURCE_LOCK eomc_install)
add_test(NAME deb_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deb_package.sh ${PROJECT_BINARY_DIR} ${PROJECT_VERSION} ${PROJECT_SOURCE_DIR})
set_tests_properties(deb_package PROPERTIES TIMEOUT 300 RESOURCE_LOCK eomc_install)

# The Python modules (build/python: eomc and the tractor's solver) under pytest.
if(EOMC_PYTHON)
  add_test(NAME python_module COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_module PROPERTIES TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;EOMC_EXE=$<TARGET_FILE:eomc>;EOMC_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()

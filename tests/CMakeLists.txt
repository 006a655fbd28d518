# eomc tests: GoogleTest suites run by CTest.
find_package(GTest REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
include(GoogleTest)

# One folder per stage and one for the runtime, as the sources; models/ holds the seed models'
# references (the tractor, the shuttle, the tram); support/ the shared helpers and test systems,
# data/ the shared test models and reference tables.
add_executable(eomc_tests
  model/test_loader_errors.cpp
  model/test_conditions.cpp
  model/test_hardening.cpp
  model/test_expansion_limits.cpp
  model/test_force_law_validation.cpp
  derive/test_small_models.cpp
  derive/test_force_laws.cpp
  derive/test_multibody_routes.cpp
  check/test_route_check.cpp
  output/test_printers.cpp
  output/test_emit.cpp
  output/test_emitted_names.cpp
  output/test_output_safety.cpp
  output/test_generated_models.cpp
  output/test_canonical_order.cpp
  analysis/test_simulate.cpp
  analysis/test_modes.cpp
  analysis/test_sweep.cpp
  analysis/test_study.cpp
  analysis/test_frequency_response.cpp
  analysis/test_section_stress.cpp
  analysis/test_analysis_limits.cpp
  analysis/test_statics.cpp
  analysis/test_multibody_simulation.cpp
  runtime/test_integrators.cpp
  runtime/test_dormand_prince.cpp
  runtime/test_svg_plot.cpp
  runtime/test_fast_paths.cpp
  runtime/test_nonlinear_simulation.cpp
  runtime/test_event_location.cpp
  runtime/test_cvode_events.cpp
  runtime/test_run_validation.cpp
  runtime/test_road_synthesis.cpp
  runtime/test_state_space.cpp
  runtime/test_input_signals.cpp
  runtime/test_cvode_integration.cpp
  models/test_tractor.cpp
  models/test_shuttle.cpp
  models/test_tram.cpp
  commands/test_simulate_files.cpp
  view/test_view_scene.cpp)
target_link_libraries(eomc_tests PRIVATE eomc_generator eomc_runtime eomc_model_tractor GTest::gtest_main nlohmann_json::nlohmann_json)
target_include_directories(eomc_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support ${CMAKE_CURRENT_SOURCE_DIR})  # and "bench/..."
target_compile_definitions(eomc_tests PRIVATE
  EOMC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  EOMC_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(eomc_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
add_subdirectory(bench)

# Large-motion models (hand-written MultibodyEquations): the expression tape, the interpreted
# rt::MultibodyModel and the emitted solver compiled on the fly. An executable of their own: it
# links the generator only up to analysis/ (compile-and-load), not the whole suite.
add_executable(eomc_multibody_tests runtime/test_multibody_model.cpp output/test_multibody_emit.cpp)
target_link_libraries(eomc_multibody_tests PRIVATE eomc_analysis eomc_runtime GTest::gtest_main)
target_include_directories(eomc_multibody_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(eomc_multibody_tests PRIVATE EOMC_TEST_SCRATCH="${CMAKE_CURRENT_BINARY_DIR}/scratch")
gtest_discover_tests(eomc_multibody_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# Every model in models/ emits and prints the same bytes in two processes (other working
# directory, other environment size, another load address of libginac and so another GiNaC
# hash order).
add_test(NAME output.SameBytesAcrossRuns
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/output/same_bytes_across_runs.sh $<TARGET_FILE:eomc> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/same_bytes_scratch)
set_tests_properties(output.SameBytesAcrossRuns PROPERTIES TIMEOUT 600)

# eomc view in Debian's headless Chromium: three pages load with no console error and their
# screenshots match tests/data/view/ (tests/view/browser_test.py; about 30 s).
find_program(EOMC_CHROMIUM NAMES chromium chromium-browser)
find_package(Python3 COMPONENTS Interpreter)
if(EOMC_CHROMIUM AND Python3_Interpreter_FOUND)
  add_test(NAME view.Browser
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/view/browser_test.py $<TARGET_FILE:eomc> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/view_scratch)
  set_tests_properties(view.Browser PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "[1-9][0-9]* passed, 0 failed")
else()
  message(WARNING "chromium not found: the browser test of eomc view (view.Browser) is not added; scripts/setup.sh installs it")
endif()
# scripts/tractor.sh and scripts/test.sh share build/: the test command's configure keeps the main
# job's compile commands (scripts/configure.sh).
if(EOMC_PYTHON)
  add_test(NAME scripts.SameBuildForMainJobAndTests
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/same_build_for_main_job_and_tests.sh ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/same_build_scratch)
  set_tests_properties(scripts.SameBuildForMainJobAndTests PROPERTIES TIMEOUT 300)
endif()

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
add_test(NAME deb_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deb_package.sh ${PROJECT_BINARY_DIR} ${PROJECT_VERSION} ${PROJECT_SOURCE_DIR}
                                   ${eomc_test_python})
set_tests_properties(deb_package PROPERTIES TIMEOUT 300 RESOURCE_LOCK eomc_install)

# The Python modules (build/python: eomc and the tractor's solver) under pytest.
if(EOMC_PYTHON)
  add_test(NAME python_module COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_module PROPERTIES TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;EOMC_EXE=$<TARGET_FILE:eomc>;EOMC_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()

# The runtime: numeric side of eomc (Eigen, fmt, SUNDIALS CVODE; never GiNaC). Integrators, the simulation
# driver, stability limits, input programs and plots; generated solvers link only this.
# In-tree and installed it is eomc::runtime; its headers are included as "eomc/....hpp".
add_library(eomc_runtime STATIC
  eomc/runge_kutta.cpp
  eomc/dormand_prince.cpp
  eomc/lti_exponential.cpp
  eomc/stability.cpp
  eomc/simulation.cpp
  eomc/nonlinear_run.cpp
  eomc/nonlinear_simulation.cpp
  eomc/cvode_integration.cpp
  eomc/jacobian_check.cpp
  eomc/expression_program.cpp
  eomc/expression_tape.cpp
  eomc/multibody_model.cpp
  eomc/emitted_linear_model.cpp
  eomc/input_signals.cpp
  eomc/svg_plot.cpp
  eomc/modal_analysis.cpp
  eomc/model_program.cpp
  eomc/statistics.cpp
  eomc/state_space.cpp
  eomc/frequency_response.cpp
  eomc/road_spectrum.cpp
  eomc/comfort_weighting.cpp
  eomc/road_synthesis.cpp
  eomc/force_law.cpp
  eomc/force_law_model.cpp
  eomc/section_stress.cpp)
add_library(eomc::runtime ALIAS eomc_runtime)
target_include_directories(eomc_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(eomc_runtime PUBLIC Eigen3::Eigen fmt::fmt Threads::Threads
  SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense)
set_target_properties(eomc_runtime PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME runtime)
install(TARGETS eomc_runtime EXPORT eomc-targets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
# The library as built (with its debug information, about 150 MB at RelWithDebInfo) for the
# package eomc-dbg: eomcConfig.cmake links it for a consumer's Debug builds when it is installed.
# The package eomc ships the library without it (cmake/strip_archives.cmake). A plain
# `cmake --install` installs the library as built and no second copy.
install(FILES $<TARGET_FILE:eomc_runtime> DESTINATION lib/debug/${CMAKE_INSTALL_LIBDIR} COMPONENT dbg EXCLUDE_FROM_ALL)
# Every header but the two internal to the runtime (its CVODE adapter and the nonlinear
# integrators' bookkeeping, included only by nonlinear_simulation.cpp).
install(DIRECTORY eomc/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/eomc FILES_MATCHING PATTERN "*.hpp"
        PATTERN "cvode_integration.hpp" EXCLUDE PATTERN "nonlinear_run.hpp" EXCLUDE)

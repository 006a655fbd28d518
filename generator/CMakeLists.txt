# The generator: GiNaC side of eomc (model loading, symbolic routes, printing) and the eomc command.
add_library(eomc_generator STATIC
  model_error.cpp
  output_files.cpp
  load_model.cpp
  symbols.cpp
  special_functions.cpp
  linear_form.cpp
  kinematics.cpp
  lagrange_route.cpp
  newton_euler_route.cpp
  bonds.cpp
  route_check.cpp
  gauss_jordan.cpp
  solve.cpp
  print_equations.cpp
  print_bonds.cpp
  pipeline.cpp
  conditions.cpp
  scenario.cpp
  emit_cpp.cpp
  compile_model.cpp
  simulate_command.cpp
  modes_command.cpp
  zero_modes.cpp
  sweep.cpp
  cli.cpp)
target_include_directories(eomc_generator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Where compile-on-the-fly finds the runtime's and Eigen's headers.
get_target_property(eomc_eigen_include Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
list(GET eomc_eigen_include 0 eomc_eigen_include)
target_compile_definitions(eomc_generator PRIVATE
  EOMC_RUNTIME_INCLUDE_DIR="${PROJECT_SOURCE_DIR}/runtime"
  EOMC_EIGEN_INCLUDE_DIR="${eomc_eigen_include}")
target_link_libraries(eomc_generator PUBLIC eomc_runtime PkgConfig::GINAC fmt::fmt tomlplusplus::tomlplusplus CLI11::CLI11 ${CMAKE_DL_LIBS})

add_executable(eomc main.cpp)
target_link_libraries(eomc PRIVATE eomc_generator)

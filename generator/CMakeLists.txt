# The generator: GiNaC side of eomc, one library per stage in the order of the data flow
#   model -> derive -> check -> output -> analysis -> view -> commands
# (runtime/ below all of them: every stage may use it). Each stage links only the stages below it, and each sees only
# its own folder and theirs: headers are included as "stage/file.hpp" through an include view
# per stage (a directory holding one link, to the stage's folder), so an include against the
# flow (say "output/emit_cpp.hpp" from derive/) fails to compile.

# eomc_stage(NAME SOURCES... [BELOW stage...] [PUBLIC_LIBS lib...])
function(eomc_stage name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;BELOW;PUBLIC_LIBS")
  set(view ${CMAKE_CURRENT_BINARY_DIR}/include_view/${name})
  file(MAKE_DIRECTORY ${view})
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${name} ${view}/${name} SYMBOLIC)
  list(TRANSFORM arg_SOURCES PREPEND ${name}/)
  add_library(eomc_${name} STATIC ${arg_SOURCES})
  set_target_properties(eomc_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)  # the Python module links them
  target_include_directories(eomc_${name} PUBLIC ${view})
  list(TRANSFORM arg_BELOW PREPEND eomc_)
  target_link_libraries(eomc_${name} PUBLIC ${arg_BELOW} ${arg_PUBLIC_LIBS})
endfunction()

# The model file to plain data (the IR with source locations), `when` conditions, and the
# symbol table: one GiNaC symbol per parameter, coordinate, input and interaction force.
eomc_stage(model
  SOURCES model_error.cpp source_file.cpp load_model.cpp read_symbol_tables.cpp read_bodies.cpp read_elements.cpp read_force_laws.cpp
          read_joints_and_loads.cpp read_multibody.cpp condition_syntax.cpp conditions.cpp symbols.cpp expression_parser.cpp
          special_functions.cpp evaluate.cpp beam_sections.cpp
  PUBLIC_LIBS eomc_runtime PkgConfig::GINAC fmt::fmt tomlplusplus::tomlplusplus)

# The equations: kinematics, the Lagrange and Newton-Euler routes, bonds, exact solution.
eomc_stage(derive
  SOURCES linear_form.cpp system_columns.cpp kinematics.cpp lagrange_route.cpp newton_euler_route.cpp newton_euler_elements.cpp bonds.cpp force_laws.cpp gauss_jordan.cpp
          solve.cpp multibody_kinematics.cpp multibody_trig.cpp multibody_lagrange.cpp multibody_newton_euler.cpp multibody_derivation.cpp multibody_linearization.cpp
          pipeline.cpp
  BELOW model
  PUBLIC_LIBS Eigen3::Eigen)

# The proofs: the two routes compared entry by entry, the bond congruences.
eomc_stage(check
  SOURCES route_check.cpp check_derivation.cpp zero_modes.cpp sanity_checks.cpp multibody_check.cpp
  BELOW derive)

# What leaves the generator: printed equations and bonds, emitted C++, output files.
eomc_stage(output
  SOURCES output_files.cpp print_equations.cpp print_bonds.cpp emit_cpp.cpp emitted_names.cpp emit_force_laws.cpp emit_python.cpp program_compiler.cpp
          model_program.cpp canonical_order.cpp print_multibody.cpp multibody_program.cpp emit_multibody.cpp
  BELOW check)

# What a user asks of a derived model, with no command line and no file writing: scenario and
# road files to data, modes, frequency response, PSD and comfort, statics, simulation (linear and
# nonlinear), section stresses, studies and sweeps (topology cache, threads and MPI ranks), and
# compile-and-load of an emitted solver. The Python module stands on this stage too.
eomc_stage(analysis
  SOURCES scenario.cpp road_file.cpp compile_model.cpp ranks.cpp topology_cache.cpp section_stresses.cpp modes.cpp
          frequency_response.cpp psd.cpp statics.cpp simulation.cpp nonlinear_case.cpp multibody_case.cpp sweep.cpp study.cpp
  BELOW output
  PUBLIC_LIBS ${CMAKE_DL_LIBS})
if(MPI_CXX_FOUND)
  # Only ranks.cpp sees MPI (its headers, flags and EOMC_WITH_MPI): MPI found on a later configure
  # (the test command installs it after the main job) recompiles that file, not every analysis.
  target_link_libraries(eomc_analysis PUBLIC $<LINK_ONLY:MPI::MPI_CXX>)
  set_source_files_properties(analysis/ranks.cpp PROPERTIES
    COMPILE_DEFINITIONS EOMC_WITH_MPI=1
    # As system headers, as an imported target's would be: -Werror does not judge OpenMPI's.
    COMPILE_OPTIONS "-isystem$<JOIN:$<TARGET_PROPERTY:MPI::MPI_CXX,INTERFACE_INCLUDE_DIRECTORIES>,;-isystem>;$<TARGET_PROPERTY:MPI::MPI_CXX,INTERFACE_COMPILE_OPTIONS>")
endif()
# Where compile-on-the-fly finds the runtime's and Eigen's headers.
get_target_property(eomc_eigen_include Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
list(GET eomc_eigen_include 0 eomc_eigen_include)
target_compile_definitions(eomc_analysis PRIVATE
  EOMC_RUNTIME_INCLUDE_DIR="${PROJECT_SOURCE_DIR}/runtime"
  EOMC_RUNTIME_LIBRARY="$<TARGET_FILE:eomc_runtime>"
  EOMC_INSTALL_INCLUDE_DIR="${CMAKE_INSTALL_INCLUDEDIR}"
  EOMC_INSTALL_LIB_DIR="${CMAKE_INSTALL_LIBDIR}"
  EOMC_VERSION="${PROJECT_VERSION}"
  EOMC_EIGEN_INCLUDE_DIR="${eomc_eigen_include}")

# The 3D view of a model, its modes and its runs: the scene as data and one self-contained HTML
# page. three.js comes from the npm registry (third_party/npm, `npm ci` by scripts/setup.sh, its
# version pinned in package-lock.json); it and the viewer script are compiled into the library,
# so that eomc writes the same page from the build tree and installed, with no network.
set(EOMC_THREE_DIR "${PROJECT_SOURCE_DIR}/third_party/npm/node_modules/three" CACHE PATH "the three npm package eomc view inlines")
set(eomc_three_files ${EOMC_THREE_DIR}/build/three.module.min.js ${EOMC_THREE_DIR}/examples/jsm/controls/OrbitControls.js
                     ${EOMC_THREE_DIR}/LICENSE ${EOMC_THREE_DIR}/package.json)
foreach(f IN LISTS eomc_three_files)
  if(NOT EXISTS ${f})
    message(FATAL_ERROR "three.js is missing (${f}): run scripts/setup.sh, which runs `npm ci` in third_party/npm, "
                        "or set EOMC_THREE_DIR to an installed three package")
  endif()
endforeach()
file(READ ${EOMC_THREE_DIR}/package.json eomc_three_package)
string(JSON eomc_three_version GET "${eomc_three_package}" version)
file(READ ${PROJECT_SOURCE_DIR}/third_party/npm/package.json eomc_three_pin)
string(JSON eomc_three_pinned GET "${eomc_three_pin}" dependencies three)
if(NOT eomc_three_version STREQUAL eomc_three_pinned)
  message(FATAL_ERROR "three.js ${eomc_three_version} is installed, third_party/npm pins ${eomc_three_pinned}: run scripts/setup.sh")
endif()
set(eomc_three_version_file ${CMAKE_CURRENT_BINARY_DIR}/three_version.txt)
file(CONFIGURE OUTPUT ${eomc_three_version_file} CONTENT "${eomc_three_version}\n")
set(eomc_view_assets ${CMAKE_CURRENT_BINARY_DIR}/view_assets.cpp)
add_custom_command(
  OUTPUT ${eomc_view_assets}
  COMMAND ${CMAKE_COMMAND} -DOUT=${eomc_view_assets} -DNAMESPACE=eomc::detail
          "-DFILES=three_module_js=${EOMC_THREE_DIR}/build/three.module.min.js;orbit_controls_js=${EOMC_THREE_DIR}/examples/jsm/controls/OrbitControls.js;three_license=${EOMC_THREE_DIR}/LICENSE;three_version_text=${eomc_three_version_file};viewer_js=${CMAKE_CURRENT_SOURCE_DIR}/view/viewer.js"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${eomc_three_files} ${eomc_three_version_file} ${CMAKE_CURRENT_SOURCE_DIR}/view/viewer.js ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding three.js ${eomc_three_version} and the viewer script"
  VERBATIM)
find_package(nlohmann_json 3 REQUIRED)
eomc_stage(view
  SOURCES view_scene.cpp view_layout.cpp view_html.cpp
  BELOW analysis)
target_sources(eomc_view PRIVATE ${eomc_view_assets})
target_link_libraries(eomc_view PRIVATE nlohmann_json::nlohmann_json)

# The command line: one file per subcommand (its options, then the analysis, then its files).
eomc_stage(commands
  SOURCES command_options.cpp print_command.cpp check_command.cpp emit_command.cpp simulate_command.cpp study_command.cpp
          stress_report.cpp modes_command.cpp sweep_command.cpp frf_command.cpp psd_command.cpp statics_command.cpp view_command.cpp cli.cpp
  BELOW view
  PUBLIC_LIBS CLI11::CLI11)
target_compile_definitions(eomc_commands PRIVATE EOMC_VERSION="${PROJECT_VERSION}")

# The whole generator, for the tests and benchmarks.
add_library(eomc_generator INTERFACE)
target_link_libraries(eomc_generator INTERFACE eomc_commands)

add_executable(eomc commands/main.cpp)
add_executable(eomc::eomc ALIAS eomc)  # the name eomc_add_model() uses, in-tree and installed
target_link_libraries(eomc PRIVATE eomc_commands)

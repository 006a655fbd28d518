# eomc_add_model(): an emitted solver as a library target, regenerated at build time. The same
# file serves this source tree (eomc::eomc is an ALIAS of the eomc target) and an installed eomc
# (find_package(eomc) includes it; eomc::eomc is then the imported executable).
#
#   eomc_add_model(TARGET name MODEL file [OUTPUT_DIR dir] [PYTHON [PYTHON_NO_INSTALL]])
#
# runs `eomc emit` on MODEL (relative to the current source directory) whenever the model file
# or the eomc executable changes, and defines the STATIC library `name` (the emitted solver,
# linking eomc::runtime). Sources include its header as "<model>/<model>.hpp", <model> being the
# model's `name`. The files go into ${CMAKE_CURRENT_BINARY_DIR}/eomc_generated/<name>/<model>/
# unless OUTPUT_DIR (relative to the current source directory) names a folder for a committed
# snapshot, as this repository keeps generated/tractor/; the include directory is then the
# folder's parent. A model that fails to derive fails the build with eomc's
# `file:line:col: error:` line; the stamp is not touched, so the next build tries again, and
# emit replaces files only whole (through a temporary and a rename).
#
# PYTHON also emits <model>_python.cpp, a pybind11 module named <model> around the solver, and
# builds it as the target `name`_python into ${CMAKE_BINARY_DIR}/python/ (after
# find_package(pybind11 CONFIG) in the calling project); `cmake --install` puts it into
# <prefix>/${EOMC_PYTHON_INSTALL_DIR} (default lib/python3/dist-packages, beside the eomc package)
# unless PYTHON_NO_INSTALL.
#
# The earlier form eomc_add_model(NAME MODEL_FILE) still works: it is
# eomc_add_model(TARGET eomc_model_NAME MODEL MODEL_FILE OUTPUT_DIR ${PROJECT_SOURCE_DIR}/generated/NAME).
function(eomc_add_model)
  if(ARGC EQUAL 2 AND NOT ARGV0 MATCHES "^(TARGET|MODEL|OUTPUT_DIR|PYTHON|PYTHON_NO_INSTALL)$")
    eomc_add_model(TARGET eomc_model_${ARGV0} MODEL "${ARGV1}" OUTPUT_DIR "${PROJECT_SOURCE_DIR}/generated/${ARGV0}")
    return()
  endif()
  cmake_parse_arguments(PARSE_ARGV 0 arg "PYTHON;PYTHON_NO_INSTALL" "TARGET;MODEL;OUTPUT_DIR" "")
  if(arg_UNPARSED_ARGUMENTS OR NOT arg_TARGET OR NOT arg_MODEL)
    message(FATAL_ERROR "eomc_add_model(TARGET name MODEL file [OUTPUT_DIR dir] [PYTHON [PYTHON_NO_INSTALL]]): "
                        "got '${ARGV}'")
  endif()
  get_filename_component(model_abs "${arg_MODEL}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  if(NOT EXISTS "${model_abs}")
    message(FATAL_ERROR "eomc_add_model(${arg_TARGET}): no model file ${model_abs}")
  endif()

  # The model's `name` (the key in its [model] table) names the emitted files. Configuring
  # again when the model file changes keeps the file names in step with it.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${model_abs}")
  file(STRINGS "${model_abs}" keys REGEX "^[ \t]*(\\[|name[ \t]*=)")
  set(model_name "")
  set(in_model FALSE)
  foreach(line IN LISTS keys)
    if(line MATCHES "^[ \t]*\\[")
      if(line MATCHES "^[ \t]*\\[[ \t]*model[ \t]*\\]")
        set(in_model TRUE)
      else()
        set(in_model FALSE)
      endif()
    elseif(in_model AND line MATCHES "^[ \t]*name[ \t]*=[ \t]*\"([A-Za-z][A-Za-z0-9_]*)\"")
      set(model_name "${CMAKE_MATCH_1}")
      break()
    endif()
  endforeach()
  if(model_name STREQUAL "")
    get_filename_component(model_name "${model_abs}" NAME_WE)  # eomc reports the real problem
  endif()

  if(arg_OUTPUT_DIR)
    get_filename_component(out_dir "${arg_OUTPUT_DIR}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  else()
    set(out_dir "${CMAKE_CURRENT_BINARY_DIR}/eomc_generated/${arg_TARGET}/${model_name}")
  endif()
  get_filename_component(include_dir "${out_dir}" DIRECTORY)
  set(files "${out_dir}/${model_name}.hpp" "${out_dir}/${model_name}.cpp")
  set(python_flag "")
  if(arg_PYTHON)
    set(python_flag --python)
    list(APPEND files "${out_dir}/${model_name}_python.cpp")
  endif()

  # The banner names the model file relative to the project, so the bytes do not depend on
  # where the checkout is.
  file(RELATIVE_PATH model_rel "${PROJECT_SOURCE_DIR}" "${model_abs}")
  get_target_property(eomc_real eomc::eomc ALIASED_TARGET)
  if(eomc_real)
    set(eomc_dep ${eomc_real})  # in-tree: a target-level and a file-level dependency
  else()
    set(eomc_dep "$<TARGET_FILE:eomc::eomc>")  # installed: a new eomc regenerates
  endif()
  file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/eomc_generated")
  set(stamp "${CMAKE_CURRENT_BINARY_DIR}/eomc_generated/${arg_TARGET}.stamp")
  add_custom_command(
    OUTPUT "${stamp}"
    COMMAND "$<TARGET_FILE:eomc::eomc>" emit "${model_rel}" -o "${out_dir}" ${python_flag}
    COMMAND "${CMAKE_COMMAND}" -E touch "${stamp}"
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
    DEPENDS "${model_abs}" ${eomc_dep}
    BYPRODUCTS ${files}
    COMMENT "eomc: emitting ${arg_TARGET} from ${model_rel}"
    VERBATIM)
  add_custom_target(${arg_TARGET}_generate DEPENDS "${stamp}")
  add_library(${arg_TARGET} STATIC "${out_dir}/${model_name}.cpp")
  add_dependencies(${arg_TARGET} ${arg_TARGET}_generate)
  target_include_directories(${arg_TARGET} PUBLIC "${include_dir}")
  target_link_libraries(${arg_TARGET} PUBLIC eomc::runtime)
  set_target_properties(${arg_TARGET} PROPERTIES POSITION_INDEPENDENT_CODE ON)

  if(arg_PYTHON)
    if(NOT COMMAND pybind11_add_module)
      message(FATAL_ERROR "eomc_add_model(${arg_TARGET} ... PYTHON): call find_package(pybind11 CONFIG) first")
    endif()
    pybind11_add_module(${arg_TARGET}_python MODULE "${out_dir}/${model_name}_python.cpp")
    add_dependencies(${arg_TARGET}_python ${arg_TARGET}_generate)
    target_link_libraries(${arg_TARGET}_python PRIVATE ${arg_TARGET})
    set_target_properties(${arg_TARGET}_python PROPERTIES
      OUTPUT_NAME ${model_name}
      LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/python")
    # `cmake --install` puts the module where eomc's own package goes, so `import <model>` works
    # with the same PYTHONPATH (none for /usr). PYTHON_NO_INSTALL: a module for tests only.
    if(NOT arg_PYTHON_NO_INSTALL)
      if(NOT EOMC_PYTHON_INSTALL_DIR)
        set(EOMC_PYTHON_INSTALL_DIR "lib/python3/dist-packages")
      endif()
      install(TARGETS ${arg_TARGET}_python LIBRARY DESTINATION "${EOMC_PYTHON_INSTALL_DIR}")
    endif()
  endif()
endfunction()

# The Python module eomc (pybind11): the analysis stage's derive, check, modes and simulate as
# functions, built into ${CMAKE_BINARY_DIR}/python/ (PYTHONPATH=build/python), beside the
# solver modules of eomc_add_model(... PYTHON).
pybind11_add_module(eomc_python MODULE module.cpp bindings.cpp model/expose_model_error.cpp derive/expose_pipeline.cpp
                    check/expose_check.cpp analysis/expose_modes.cpp analysis/expose_simulation.cpp)
target_include_directories(eomc_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(eomc_python PRIVATE eomc_analysis)
target_compile_definitions(eomc_python PRIVATE EOMC_VERSION="${PROJECT_VERSION}")
set_target_properties(eomc_python PROPERTIES
  OUTPUT_NAME eomc
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)

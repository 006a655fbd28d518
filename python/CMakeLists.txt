# The Python module eomc (pybind11): the analysis stage's derive, check, modes and simulate as
# functions, built into ${CMAKE_BINARY_DIR}/python/ (PYTHONPATH=build/python), beside the
# solver modules of eomc_add_model(... PYTHON).
pybind11_add_module(eomc_python MODULE eomc_module.cpp)
target_link_libraries(eomc_python PRIVATE eomc_analysis)
target_compile_definitions(eomc_python PRIVATE EOMC_VERSION="${PROJECT_VERSION}")
set_target_properties(eomc_python PROPERTIES
  OUTPUT_NAME eomc
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)

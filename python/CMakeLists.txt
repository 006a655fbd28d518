# The Python module eomc (pybind11): the analysis stage's derive, check, modes and simulate as
# functions, built into ${CMAKE_BINARY_DIR}/python/ (PYTHONPATH=build/python), beside the
# solver modules of eomc_add_model(... PYTHON).
pybind11_add_module(eomc_python MODULE module.cpp bindings.cpp model/expose_model_error.cpp derive/expose_pipeline.cpp
                    check/expose_check.cpp analysis/expose_modes.cpp analysis/expose_simulation.cpp analysis/expose_view.cpp)
target_include_directories(eomc_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(eomc_python PRIVATE eomc_analysis eomc_view)
target_compile_definitions(eomc_python PRIVATE EOMC_VERSION="${PROJECT_VERSION}")
set_target_properties(eomc_python PROPERTIES
  OUTPUT_NAME eomc
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)

# Installed where Debian's python3 finds it: <prefix>/lib/python3/dist-packages (/usr in the
# .deb), so that `import eomc` works after `apt install ./eomc_*.deb` with no PYTHONPATH, and
# with PYTHONPATH=<prefix>/lib/python3/dist-packages after `cmake --install` to a prefix.
set(EOMC_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING "where the eomc Python module installs, relative to the prefix")
install(TARGETS eomc_python LIBRARY DESTINATION ${EOMC_PYTHON_INSTALL_DIR})
install(FILES eomc.pyi DESTINATION ${EOMC_PYTHON_INSTALL_DIR})

# The Python package eomc: the extension eomc._eomc (pybind11, the analysis library's functions)
# and a small pure-Python layer (eomc/__init__.py: signatures, docstrings, result classes), built
# into ${CMAKE_BINARY_DIR}/python/eomc/ (PYTHONPATH=build/python), beside the solver modules of
# eomc_add_model(... PYTHON).
pybind11_add_module(eomc_python MODULE module.cpp bindings.cpp model/expose_model_error.cpp derive/expose_pipeline.cpp
                    check/expose_check.cpp analysis/expose_modes.cpp analysis/expose_simulation.cpp
                    analysis/expose_statics.cpp analysis/expose_frequency_response.cpp analysis/expose_psd.cpp
                    analysis/expose_sweep.cpp analysis/expose_study.cpp output/expose_emit.cpp
                    analysis/expose_view.cpp)
target_include_directories(eomc_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(eomc_python PRIVATE eomc_analysis eomc_view)
target_compile_definitions(eomc_python PRIVATE EOMC_VERSION="${PROJECT_VERSION}")
set(eomc_package_dir ${CMAKE_BINARY_DIR}/python/eomc)
set_target_properties(eomc_python PROPERTIES
  OUTPUT_NAME _eomc
  LIBRARY_OUTPUT_DIRECTORY ${eomc_package_dir})

# The pure-Python files, copied into the build tree's package at build time (an edit shows at the
# next build, no reconfigure needed).
set(eomc_package_files __init__.py _results.py __init__.pyi py.typed)
set(eomc_package_outputs "")
foreach(f IN LISTS eomc_package_files)
  add_custom_command(OUTPUT ${eomc_package_dir}/${f}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/eomc/${f} ${eomc_package_dir}/${f}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/eomc/${f}
                     COMMENT "eomc package: ${f}")
  list(APPEND eomc_package_outputs ${eomc_package_dir}/${f})
endforeach()
add_custom_target(eomc_python_package ALL DEPENDS ${eomc_package_outputs})
add_dependencies(eomc_python eomc_python_package)

# Installed where Debian's python3 finds it: <prefix>/lib/python3/dist-packages/eomc/ (/usr in the
# .deb), so that `import eomc` works after `apt install ./eomc_*.deb` with no PYTHONPATH, and
# with PYTHONPATH=<prefix>/lib/python3/dist-packages after `cmake --install` to a prefix.
set(EOMC_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING "where the eomc Python package installs, relative to the prefix")
install(TARGETS eomc_python LIBRARY DESTINATION ${EOMC_PYTHON_INSTALL_DIR}/eomc)
list(TRANSFORM eomc_package_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/eomc/)
install(FILES ${eomc_package_files} DESTINATION ${EOMC_PYTHON_INSTALL_DIR}/eomc)

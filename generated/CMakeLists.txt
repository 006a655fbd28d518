# The emitted solvers of this repository, regenerated at build time from their model files
# (cmake/eomc.cmake) into committed snapshots (OUTPUT_DIR): tests/output/test_emit.cpp checks that the
# committed files are fresh. With EOMC_PYTHON the tractor is also a Python module
# (build/python/tractor*.so).
if(EOMC_PYTHON)
  eomc_add_model(TARGET eomc_model_tractor MODEL ../models/tractor.toml OUTPUT_DIR tractor PYTHON)
else()
  eomc_add_model(TARGET eomc_model_tractor MODEL ../models/tractor.toml OUTPUT_DIR tractor)
endif()

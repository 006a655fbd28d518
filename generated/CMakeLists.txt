# The emitted solvers of this repository, regenerated at build time from their model files
# (cmake/eomc.cmake) into committed snapshots (OUTPUT_DIR): tests/output/test_emit.cpp (the tractor) and
# tests/output/test_canonical_order.cpp (the shuttle, with its massless
# coordinates, and the tram, with its bonds) check that the committed files are fresh. With EOMC_PYTHON the tractor is also a Python module
# (build/python/tractor*.so, for the tests and the docs: not installed).
if(EOMC_PYTHON)
  eomc_add_model(TARGET eomc_model_tractor MODEL ../models/tractor.toml OUTPUT_DIR tractor PYTHON PYTHON_NO_INSTALL)
else()
  eomc_add_model(TARGET eomc_model_tractor MODEL ../models/tractor.toml OUTPUT_DIR tractor)
endif()
eomc_add_model(TARGET eomc_model_shuttle MODEL ../models/shuttle.toml OUTPUT_DIR shuttle)
eomc_add_model(TARGET eomc_model_tram MODEL ../models/tram.toml OUTPUT_DIR tram)

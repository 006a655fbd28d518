# The emitted solvers, regenerated at build time from their model files (cmake/eomc.cmake).
eomc_add_model(tractor ../models/tractor.toml)

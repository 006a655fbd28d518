#!/usr/bin/env bash
# Builds eomc (warnings as errors) and runs the whole test suite with CTest. It reuses the build
# of scripts/tractor.sh (the same build/ and compile commands: scripts/configure.sh), so after the
# main job it builds only the tests, the benchmarks' targets it needs and the Python modules.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh test
scripts/configure.sh -DEOMC_PYTHON=ON  # the Python module, now that setup installed pybind11 and NumPy
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)"

#!/usr/bin/env bash
# Builds eomc and runs the main job on the tractor model: both derivations and their check,
# then the thesis's bump run (soft and stiff axles) with CSV output and the plot of x10 and x12.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh build
scripts/configure.sh
cmake --build build -j"$(nproc)" --target eomc
build/generator/eomc check models/tractor.toml
mkdir -p out/tractor
build/generator/eomc print models/tractor.toml -o out/tractor/equations.txt
echo "equations of motion (Appendix C layout): out/tractor/equations.txt"
build/generator/eomc simulate models/tractor.toml models/tractor/bump.toml -o out/tractor/bump
echo "plot of x10 and x12, soft and stiff axles (thesis Figures 10 and 11): out/tractor/bump/plot.svg"

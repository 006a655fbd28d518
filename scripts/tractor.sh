#!/usr/bin/env bash
# Builds eomc and runs the main job on the tractor model: derive and print its equations.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake -S . -B build >/dev/null
cmake --build build -j"$(nproc)" --target eomc
build/generator/eomc print models/tractor.toml

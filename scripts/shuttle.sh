#!/usr/bin/env bash
# Builds eomc and runs the shuttle model: both routes checked empty and full, the modes of both
# cases, and the report's Figure 6 as a sweep (Orbiter full, both Booster tanks from empty to
# full): out/shuttle/sweep.csv and out/shuttle/sweep.svg.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh build
scripts/configure.sh
cmake --build build -j"$(nproc)" --target eomc
FULL=(--set level1=0.983 --set level3=0.983 --set level5=0.983 --set level7=0.983)
build/generator/eomc check models/shuttle.toml
build/generator/eomc check models/shuttle.toml "${FULL[@]}"
mkdir -p out/shuttle/empty out/shuttle/full
build/generator/eomc modes models/shuttle.toml -o out/shuttle/empty > out/shuttle/empty/modes.txt
build/generator/eomc modes models/shuttle.toml "${FULL[@]}" -o out/shuttle/full > out/shuttle/full/modes.txt
echo "modes, all tanks empty and all full: out/shuttle/empty/modes.txt, out/shuttle/full/modes.txt"
build/generator/eomc modes models/shuttle.toml models/shuttle/tanks.toml -o out/shuttle/cases > /dev/null
echo "the three tank cases of models/shuttle/tanks.toml: out/shuttle/cases/modes_*.csv"
build/generator/eomc modes models/shuttle.toml --set level5=0.983 --set level7=0.983 \
  --sweep level1=0:0.983:21 --sweep level3=0:0.983:21 --sweep-min-hz 5 -o out/shuttle
echo "Figure 6 (frequencies against the Booster level, Orbiter full): out/shuttle/sweep.svg"

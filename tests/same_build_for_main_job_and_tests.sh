#!/usr/bin/env bash
# CTest: the main job's configure (scripts/configure.sh on a machine with only the build
# dependencies: no tests, no Python module) and the test command's (scripts/configure.sh
# -DEOMC_PYTHON=ON, tests found) give every source the main job compiles the same compile
# command, so the test command rebuilds nothing of it. Both configures run in one scratch build
# directory, as the two scripts do in build/.
# Usage: same_build_for_main_job_and_tests.sh SOURCE_DIR SCRATCH_DIR
set -euo pipefail
source=$1 scratch=$2
rm -rf "$scratch"
mkdir -p "$scratch"
# scripts/configure.sh's cmake line, into the scratch directory.
flags=$(grep -o '^cmake -S \. -B build .*' "$source/scripts/configure.sh" | sed 's/^cmake -S \. -B build //; s/ "\$@".*//')
[ -n "$flags" ] || { echo "FAIL: no cmake line in scripts/configure.sh" >&2; exit 1; }
grep -q '^scripts/configure.sh$' "$source/scripts/tractor.sh" || { echo "FAIL: scripts/tractor.sh does not configure through scripts/configure.sh" >&2; exit 1; }
grep -q '^scripts/configure.sh ' "$source/scripts/test.sh" || { echo "FAIL: scripts/test.sh does not configure through scripts/configure.sh" >&2; exit 1; }
# shellcheck disable=SC2086
cmake -S "$source" -B "$scratch" $flags -DEOMC_PYTHON=OFF -DBUILD_TESTING=OFF >/dev/null
cp "$scratch/compile_commands.json" "$scratch/main_job.json"
# shellcheck disable=SC2086
cmake -S "$source" -B "$scratch" $flags -DEOMC_PYTHON=ON -DBUILD_TESTING=ON >/dev/null
python3 - "$scratch/main_job.json" "$scratch/compile_commands.json" <<'PY'
import json, sys
main = {e["file"]: e["command"] for e in json.load(open(sys.argv[1]))}
test = {e["file"]: e["command"] for e in json.load(open(sys.argv[2]))}
changed = [f for f in main if test.get(f) != main[f]]
if changed:
    sys.exit("FAIL: the test command's configure changes the compile command of " + ", ".join(changed[:5]))
print(f"{len(main)} sources of the main job keep their compile command; the test command adds {len(test) - len(main)}")
PY

#!/usr/bin/env bash
# Installs eomc's dependencies from Debian's archive when they are missing, by profile:
#   scripts/setup.sh build   what building eomc and its main jobs need (scripts/tractor.sh, shuttle.sh),
#                            with Node.js for three.js (eomc view)
#   scripts/setup.sh test    build, and what the whole suite adds (scripts/test.sh): GoogleTest, Google
#                            Benchmark, JSON, OpenMPI (the two-rank test), pybind11, NumPy, SciPy and
#                            pytest (the Python module and its tests), pandas, Chromium (the view's
#                            browser test)
#   scripts/setup.sh [all]   test, and clang-14 with its libFuzzer runtime (scripts/fuzz.sh; .ci/run)
set -euo pipefail
profile=${1:-all}
build=(build-essential cmake pkg-config ccache
       libginac-dev libcln-dev libeigen3-dev libfmt-dev
       libtomlplusplus-dev libcli11-dev libsundials-dev
       nodejs)  # eomc view: three.js from npm (below), compiled into eomc
test=(libgtest-dev libgmock-dev libbenchmark-dev nlohmann-json3-dev
      libopenmpi-dev openmpi-bin
      pybind11-dev python3-dev python3-numpy python3-scipy python3-pytest
      python3-pandas  # optional for users (to_pandas()); the Python tests test it
      chromium)       # eomc view's browser test, headless
fuzz=(clang-14 libclang-rt-14-dev)  # scripts/fuzz.sh: libFuzzer is in clang's runtime (libclang_rt.fuzzer)
case $profile in
  build) packages=("${build[@]}") ;;
  test) packages=("${build[@]}" "${test[@]}") ;;
  all) packages=("${build[@]}" "${test[@]}" "${fuzz[@]}") ;;
  *) echo "usage: scripts/setup.sh [build|test|all]" >&2; exit 1 ;;
esac
# Optional, for tests/bench/bench_multibody only (the engines the large-motion rhs is measured
# against; the build and every test do without them): EOMC_BENCH_ENGINES=1 scripts/setup.sh
if [ "${EOMC_BENCH_ENGINES:-0}" = 1 ]; then packages+=(libmujoco-dev libsimbody-dev python3-sympy); fi
missing=()
# Debian's nodejs comes without npm (its own package); a nodejs that bundles npm conflicts with it.
command -v npm >/dev/null 2>&1 || packages+=(npm)
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup ($profile): installing ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; fi
  $SUDO apt-get update -qq
  # --no-install-recommends: the recommended extras (documentation, other compilers) are not needed.
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup ($profile): all dependencies present"
fi

# three.js for eomc view, from the npm registry at the version third_party/npm/package-lock.json
# pins (with its integrity hash); compiled into eomc at build time, nothing fetched later.
npm_dir="$(cd "$(dirname "$0")/.." && pwd)/third_party/npm"
pinned="$(sed -n 's/.*"three": *"\([^"]*\)".*/\1/p' "$npm_dir/package.json")"
installed=""  # none on a fresh checkout (and under pipefail a missing file must not end the script)
if [ -f "$npm_dir/node_modules/three/package.json" ]; then
  installed="$(sed -n 's/^ *"version": *"\([^"]*\)".*/\1/p' "$npm_dir/node_modules/three/package.json" | head -1)"
fi
if [ "$installed" != "$pinned" ]; then
  echo "setup: npm ci in third_party/npm (three $pinned)"
  (cd "$npm_dir" && npm ci --no-audit --no-fund --ignore-scripts)
else
  echo "setup: three $pinned present"
fi

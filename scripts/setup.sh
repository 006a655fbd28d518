#!/usr/bin/env bash
# Installs eomc's dependencies from Debian's archive when they are missing, by profile:
#   scripts/setup.sh build   what building eomc and its main jobs need (scripts/tractor.sh, shuttle.sh)
#   scripts/setup.sh test    build, and what the whole suite adds (scripts/test.sh): GoogleTest, Google
#                            Benchmark, JSON, OpenMPI (the two-rank test), pybind11, NumPy, SciPy and
#                            pytest (the Python module and its tests)
#   scripts/setup.sh [all]   test, and clang-14 with its libFuzzer runtime (scripts/fuzz.sh; .ci/run)
set -euo pipefail
profile=${1:-all}
build=(build-essential cmake pkg-config ccache
       libginac-dev libcln-dev libeigen3-dev libfmt-dev
       libtomlplusplus-dev libcli11-dev libsundials-dev)
test=(libgtest-dev libgmock-dev libbenchmark-dev nlohmann-json3-dev
      libopenmpi-dev openmpi-bin
      pybind11-dev python3-dev python3-numpy python3-scipy python3-pytest)
fuzz=(clang-14 libclang-rt-14-dev)  # scripts/fuzz.sh: libFuzzer is in clang's runtime (libclang_rt.fuzzer)
case $profile in
  build) packages=("${build[@]}") ;;
  test) packages=("${build[@]}" "${test[@]}") ;;
  all) packages=("${build[@]}" "${test[@]}" "${fuzz[@]}") ;;
  *) echo "usage: scripts/setup.sh [build|test|all]" >&2; exit 1 ;;
esac
missing=()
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

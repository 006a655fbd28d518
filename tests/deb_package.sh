#!/usr/bin/env bash
# CTest: builds the .deb with CPack from this build and checks its file list (the command, the
# runtime library and headers, the CMake package) and its Depends (GiNaC, CLN, fmt runtime
# libraries; Eigen, fmt and SUNDIALS -dev packages for consumers).
# Usage: deb_package.sh BUILD_DIR VERSION SOURCE_DIR [PYTHON_EXE]
set -euo pipefail
build=$1 version=$2 source=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cpack -G DEB --config "$build/CPackConfig.cmake" -B "$tmp" >/dev/null
deb=$(ls "$tmp"/eomc_"$version"_*.deb)
echo "built $(basename "$deb")"
files=$(dpkg-deb -c "$deb" | awk '{print $6}')
for f in ./usr/bin/eomc ./usr/lib/libeomc_runtime.a ./usr/include/eomc/simulation.hpp \
         ./usr/include/eomc/generated_model.hpp ./usr/include/eomc/python_model.hpp \
         ./usr/include/eomc/nonlinear_model.hpp ./usr/include/eomc/nonlinear_simulation.hpp \
         ./usr/lib/cmake/eomc/eomcConfig.cmake ./usr/lib/cmake/eomc/eomcConfigVersion.cmake \
         ./usr/lib/cmake/eomc/eomc-targets.cmake ./usr/lib/cmake/eomc/eomc.cmake; do
  grep -qxF "$f" <<<"$files" || { echo "FAIL: $f missing from the package:" >&2; echo "$files" >&2; exit 1; }
done
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
for p in libginac11 libcln6 libfmt9 libeigen3-dev libfmt-dev libsundials-dev; do
  grep -qE "(^|, )$p( |,|$)" <<<"$depends" || { echo "FAIL: Depends lacks $p" >&2; exit 1; }
done
# The packaged command runs (unpacked, not installed: dpkg -i would change this machine's /usr).
dpkg-deb -x "$deb" "$tmp/root"
v=$("$tmp/root/usr/bin/eomc" --version)
echo "$v"
grep -q "^eomc $version (GiNaC " <<<"$v" || { echo "FAIL: the packaged eomc --version printed '$v'" >&2; exit 1; }

# With the Python package (PYTHON_EXE given): it ships in usr/lib/python3/dist-packages/eomc/,
# where Debian's python3 finds it once installed (the extension, stripped, and the pure-Python
# layer with its stub), and it imports from the unpacked package.
if [ -n "${4:-}" ]; then
  module=$(grep -E '^\./usr/lib/python3/dist-packages/eomc/_eomc\.cpython-.*\.so$' <<<"$files") ||
    { echo "FAIL: no eomc extension under usr/lib/python3/dist-packages/eomc" >&2; exit 1; }
  for f in __init__.py _results.py __init__.pyi py.typed; do
    grep -qxF "./usr/lib/python3/dist-packages/eomc/$f" <<<"$files" || { echo "FAIL: eomc/$f missing from the package" >&2; exit 1; }
  done
  for p in python3 python3-numpy; do
    grep -qE "(^|, )$p( |,|$)" <<<"$depends" || { echo "FAIL: Depends lacks $p" >&2; exit 1; }
  done
  size=$(stat -c %s "$tmp/root/$module")
  [ "$size" -lt 30000000 ] || { echo "FAIL: the packaged module is $size bytes: not stripped" >&2; exit 1; }
  pv=$(cd "$tmp" && PYTHONPATH="$tmp/root/usr/lib/python3/dist-packages" "$4" -c "import eomc; print(eomc.__version__, eomc.__file__, type(eomc.statics('$source/tests/data/models/quarter_car_liftoff.toml')).__name__)")
  echo "python: $pv"
  grep -q "^$version $tmp/root/usr/lib/python3/dist-packages/eomc/__init__.py Statics$" <<<"$pv" || { echo "FAIL: import eomc printed '$pv'" >&2; exit 1; }
fi

# `simulate --compile` of the packaged command compiles against the packaged runtime headers
# (<prefix>/include beside <prefix>/bin/eomc), not this source tree's: a compiler wrapper
# records the include directory it is given.
printf '#!/bin/sh\necho "$@" >"%s/cxx_args"\nexec c++ "$@"\n' "$tmp" >"$tmp/cxx"
chmod +x "$tmp/cxx"
CXX="$tmp/cxx" EOMC_CACHE_DIR="$tmp/cache" "$tmp/root/usr/bin/eomc" simulate "$source/tests/data/models/quarter_car.toml" \
    "$source/tests/data/models/quarter_car_step.toml" --compile -o "$tmp/sim" >/dev/null
grep -qF -- "-I$tmp/root/usr/include " "$tmp/cxx_args" ||
  { echo "FAIL: the packaged eomc compiled with: $(cat "$tmp/cxx_args")" >&2; exit 1; }
ls "$tmp/sim"/*.csv >/dev/null
echo "simulate --compile: compiled against the packaged headers"

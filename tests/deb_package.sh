#!/usr/bin/env bash
# CTest: builds the .deb with CPack from this build and checks its file list (the command, the
# runtime library and headers, the CMake package), that its binaries and the runtime library carry
# no debug information while eomc-dbgsym (the command's) and eomc-dbg (the library as built) do,
# and that its Depends are exactly the packages of the libraries its binaries link (objdump -p)
# and the -dev packages (Eigen, fmt, SUNDIALS) and compiler consumers build with.
# Usage: deb_package.sh BUILD_DIR VERSION SOURCE_DIR [PYTHON_EXE]
set -euo pipefail
build=$1 version=$2 source=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cpack -G DEB --config "$build/CPackConfig.cmake" -B "$tmp" >/dev/null
deb=$(ls "$tmp"/eomc_"$version"_*.deb)
echo "built $(basename "$deb")"
echo "Installed-Size: $(dpkg-deb -f "$deb" Installed-Size) KiB"
files=$(dpkg-deb -c "$deb" | awk '{print $6}')
for f in ./usr/bin/eomc ./usr/lib/libeomc_runtime.a ./usr/include/eomc/simulation.hpp \
         ./usr/include/eomc/generated_model.hpp ./usr/include/eomc/python_model.hpp \
         ./usr/include/eomc/emitted_linear_model.hpp ./usr/include/eomc/matrix_fwd.hpp ./usr/include/eomc/input_signals.hpp \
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
dpkg-deb -x "$deb" "$tmp/root"

# Stripped: no ELF file of the package, and no member of its static library, has debug sections
# (grep -c reads all of readelf's output: grep -q would end the pipe early, a failure under pipefail).
debug_sections() { readelf -S --wide "$1" 2>/dev/null | grep -c '\.debug_info' || true; }
while IFS= read -r f; do
  if [ "$(debug_sections "$f")" != 0 ]; then echo "FAIL: ${f#"$tmp/root"} has debug information" >&2; exit 1; fi
done < <(find "$tmp/root" -type f \( -name '*.a' -o -name '*.so' -o -perm -u+x \))
# ... which the debug packages keep: the command's by build id, the library as built.
ddeb=$(ls "$tmp"/eomc-dbgsym_"$version"_*.ddeb) || { echo "FAIL: no eomc-dbgsym package" >&2; exit 1; }
id=$(readelf -n "$tmp/root/usr/bin/eomc" | sed -n 's/.*Build ID: \(..\)\(.*\)/\1\/\2/p')
dpkg-deb -c "$ddeb" | grep -c "/usr/lib/debug/.build-id/$id.debug" >/dev/null || { echo "FAIL: eomc-dbgsym lacks the command's debug file $id" >&2; exit 1; }
dbg=$(ls "$tmp"/eomc-dbg_"$version"_*.deb) || { echo "FAIL: no eomc-dbg package" >&2; exit 1; }
dpkg-deb -x "$dbg" "$tmp/dbg"
[ "$(debug_sections "$tmp/dbg/usr/lib/debug/lib/libeomc_runtime.a")" != 0 ] ||
  { echo "FAIL: eomc-dbg's runtime library has no debug information" >&2; exit 1; }
echo "debug information apart: $(basename "$ddeb") ($id), $(basename "$dbg")"

# Depends, exactly: the packages of what the binaries link (NEEDED, resolved by ldd, owned per
# dpkg -S; dpkg-shlibdeps may name a library's package once for several of its files), then the
# packages a consumer builds with.
# The package owning a library file (usrmerge: dpkg may record it under /lib or /usr/lib).
owner() {
  local real; real=$(readlink -f "$1")
  for p in "$real" "$1" "${real/#\/usr\/lib\//\/lib\/}"; do
    o=$(dpkg -S "$p" 2>/dev/null | head -1 | cut -d: -f1)
    if [ -n "$o" ]; then echo "$o"; return; fi
  done
  echo "unowned:$1"
}
linked=$(find "$tmp/root" -type f \( -name '*.so' -o -perm -u+x \) | while IFS= read -r f; do
    file -b "$f" | grep -q '^ELF' || continue
    for lib in $(objdump -p "$f" | awk '$1 == "NEEDED" {print $2}'); do
      # "lib => path", or the loader as "path (address)"
      owner "$(ldd "$f" | awk -v l="$lib" '$1 == l {print $3; exit} substr($1, length($1) - length(l)) == "/" l {print $1; exit}')"
    done
  done | sort -u)
consumers="libeigen3-dev libfmt-dev libsundials-dev g++"
if [ -n "${4:-}" ]; then consumers="$consumers python3 python3-numpy"; fi
want=$( (echo "$linked"; tr ' ' '\n' <<<"$consumers") | sort -u)
got=$(sed 's/ *([^)]*)//g; s/, /\n/g' <<<"$depends" | sort -u)
[ "$got" = "$want" ] || { echo "FAIL: Depends is not what the binaries link plus the consumers' packages:" >&2; diff <(echo "$want") <(echo "$got") >&2; exit 1; }
echo "Depends are what the binaries link: $(tr '\n' ' ' <<<"$linked")"

# The packaged command runs (unpacked, not installed: dpkg -i would change this machine's /usr).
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

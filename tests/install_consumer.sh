#!/usr/bin/env bash
# CTest: installs this build into a temporary prefix, builds examples/consumer against it with
# find_package(eomc) alone, runs it and compares the tractor's bump peaks with the in-tree
# tractor_bump's, checks that a newer eomc regenerates the solvers; then a project whose model does not derive must fail to build with eomc's
# file:line:col: error: line, and fail again on the next build (no stale solver links); a nonlinear
# model under the installed runtime's CVODE adapter (SUNDIALS found through eomc's package).
# With a Python interpreter (the build's EOMC_PYTHON), also the installed eomc package is used, a
# solver module built by the installed eomc_add_model(... PYTHON) is imported, installed and
# imported again, and the same module built by hand with one compiler call.
# Usage: install_consumer.sh BUILD_DIR SOURCE_DIR TRACTOR_BUMP_EXE [PYTHON_EXE]
set -euo pipefail
build=$1 source=$2 tractor_bump=$3 python=${4:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
launcher=()
if command -v ccache >/dev/null; then
  # Paths under the temporary directory hashed relative to it, so the next run hits the cache.
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR="$tmp" CCACHE_NOHASHDIR=true
fi

cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
# The quarter car from a file whose stem is not its model name: the files are named by the name.
mkdir -p "$tmp/models"
cp "$source/tests/data/models/quarter_car.toml" "$tmp/models/suspension_study.toml"
cmake -S "$source/examples/consumer" -B "$tmp/consumer" -DCMAKE_PREFIX_PATH="$tmp/prefix" \
      -DQUARTER_CAR_MODEL="$tmp/models/suspension_study.toml" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >/dev/null
cmake --build "$tmp/consumer" -j2 >/dev/null
got=$("$tmp/consumer/consumer")
want=$("$tractor_bump")
echo "$got"
for key in "soft axles, RKG at 1 ms: peak" "stiff axles, exact LTI at 1 ms: peak"; do
  g=$(grep -F "$key" <<<"$got") w=$(grep -F "$key" <<<"$want")
  if [ -z "$g" ] || [ "$g" != "$w" ]; then
    echo "FAIL: consumer printed '$g', tractor_bump printed '$w'" >&2
    exit 1
  fi
done
# A new eomc (here: a newer file) regenerates both solvers; an edited model file regenerates its own.
touch "$tmp/prefix/bin/eomc"
n=$(cmake --build "$tmp/consumer" -j2 | grep -c "eomc: emitting") || true
[ "$n" = 2 ] || { echo "FAIL: a newer eomc regenerated $n solvers, not 2" >&2; exit 1; }
n=$(cmake --build "$tmp/consumer" -j2 | grep -c "eomc: emitting") || true
[ "$n" = 0 ] || { echo "FAIL: a build with nothing changed regenerated $n solvers" >&2; exit 1; }
grep -q "^quarter car (zs, zu), 5 cm road ramp, exact LTI at 1 ms: peak zs = 0\.0[5-9]" <<<"$got" ||
  { echo "FAIL: no quarter car line with an overshooting peak (above the 5 cm ramp)" >&2; exit 1; }

# A model that fails to derive: the build fails with the located error, twice.
mkdir -p "$tmp/bad"
sed 's/stiffness = "ks"/stiffness = "kss"/' "$source/tests/data/models/quarter_car.toml" >"$tmp/bad/car.toml"
line=$(grep -n 'stiffness = "kss"' "$tmp/bad/car.toml" | cut -d: -f1)
cat >"$tmp/bad/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.25)
project(bad LANGUAGES CXX)
find_package(eomc 0.2 REQUIRED)
eomc_add_model(TARGET car MODEL car.toml)
CMAKE
cmake -S "$tmp/bad" -B "$tmp/bad/build" -DCMAKE_PREFIX_PATH="$tmp/prefix" >/dev/null
for attempt in 1 2; do
  if cmake --build "$tmp/bad/build" >"$tmp/bad/log" 2>&1; then
    echo "FAIL: the build of a bad model succeeded (attempt $attempt)" >&2
    exit 1
  fi
  grep -q "^car.toml:$line:[0-9]*: error: .*kss" "$tmp/bad/log" ||
    { echo "FAIL: no located error in the failed build (attempt $attempt):" >&2; cat "$tmp/bad/log" >&2; exit 1; }
done
if ls "$tmp/bad/build"/libcar.a 2>/dev/null; then echo "FAIL: a library was built" >&2; exit 1; fi
echo "bad model: the build failed twice with car.toml:$line: error"

# The installed runtime's CVODE adapter: eomc::runtime brings SUNDIALS along (find_dependency), so
# a project running a nonlinear model under CVODE needs find_package(eomc) alone. A falling mass
# landing on a spring: the contact event at sqrt(2 h / g), h = 0.1 m, g = 9.81 m/s^2.
mkdir -p "$tmp/nl"
cat >"$tmp/nl/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.25)
project(nl LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(eomc 0.2 REQUIRED)
add_executable(nl nl.cpp)
target_link_libraries(nl PRIVATE eomc::runtime)
CMAKE
cat >"$tmp/nl/nl.cpp" <<'CPP'
#include <cmath>
#include <cstdio>
#include "eomc/nonlinear_simulation.hpp"
struct Drop : eomc::rt::NonlinearModel {
  const char* model_name() const override { return "drop"; }
  int n_states() const override { return 2; }
  int n_inputs() const override { return 0; }
  int n_outputs() const override { return 0; }
  const char* state_name(int) const override { return "z"; }
  const char* input_name(int) const override { return ""; }
  const char* output_name(int) const override { return ""; }
  int rhs(double, const double* x, const double*, double* dx) const override {
    dx[0] = x[1];
    dx[1] = -9.81 + (x[0] < 0 ? -1e4 * x[0] : 0.0);
    return 0;
  }
  int jacobian(double, const double* x, const double*, double* J) const override {
    J[0] = 0, J[1] = x[0] <= 0 ? -1e4 : 0, J[2] = 1, J[3] = 0;
    return 0;
  }
  void outputs(double, const double*, const double*, double*) const override {}
  int n_events() const override { return 1; }
  const char* event_name(int) const override { return "ground"; }
  void events(double, const double* x, const double*, double* g) const override { g[0] = -x[0]; }
};
int main() {
  Drop m;
  eomc::rt::NonlinearProblem p;
  p.x0 = Eigen::Vector2d(0.1, 0);
  p.t1 = 0.2;
  eomc::rt::NonlinearOptions o;
  o.method = eomc::rt::Method::cvode;
  auto r = eomc::rt::simulate_nonlinear(m, p, o);
  if (r.status != eomc::rt::NonlinearStatus::ok || r.events.empty()) return 1;
  const double want = std::sqrt(2 * 0.1 / 9.81);
  std::printf("cvode landing at %.9f s (closed form %.9f s)\n", r.events[0].t, want);
  return std::abs(r.events[0].t - want) < 1e-6 ? 0 : 1;
}
CPP
cmake -S "$tmp/nl" -B "$tmp/nl/build" -DCMAKE_PREFIX_PATH="$tmp/prefix" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >/dev/null
cmake --build "$tmp/nl/build" -j2 >/dev/null
"$tmp/nl/build/nl" || { echo "FAIL: the installed runtime's CVODE run" >&2; exit 1; }
# The runtime library with its debug information (the component dbg, the package eomc-dbg): a
# Debug build of the same project links it, through eomcConfig.cmake.
cmake --install "$build" --prefix "$tmp/prefix" --component dbg >/dev/null
cmake -S "$tmp/nl" -B "$tmp/nl/debug" -DCMAKE_PREFIX_PATH="$tmp/prefix" -DCMAKE_BUILD_TYPE=Debug "${launcher[@]}" >/dev/null
n=$(cmake --build "$tmp/nl/debug" -v 2>&1 | grep -c "$tmp/prefix/lib/debug/lib/libeomc_runtime.a") || true
[ "$n" != 0 ] || { echo "FAIL: a Debug build does not link the runtime library of eomc-dbg" >&2; exit 1; }
"$tmp/nl/debug/nl" >/dev/null || { echo "FAIL: the Debug build's CVODE run" >&2; exit 1; }
echo "Debug builds link lib/debug/lib/libeomc_runtime.a"

# The installed eomc_add_model(... PYTHON): the quarter car as a Python module; and the eomc
# package itself from <prefix>/lib/python3/dist-packages/eomc/ (where /usr's python3 looks).
if [ -n "$python" ]; then
  pv=$(cd "$tmp" && PYTHONPATH="$tmp/prefix/lib/python3/dist-packages" "$python" -c '
import eomc
text, identical = eomc.check("'"$source"'/tests/data/models/quarter_car.toml")
d = eomc.derive("'"$source"'/tests/data/models/quarter_car.toml")
print(eomc.__version__, identical, type(d).__name__, eomc.__file__)')
  grep -q " True Equations $tmp/prefix/lib/python3/dist-packages/eomc/__init__.py$" <<<"$pv" ||
    { echo "FAIL: the installed package printed '$pv'" >&2; exit 1; }
  echo "installed python module: $pv"
  mkdir -p "$tmp/py"
  cat >"$tmp/py/CMakeLists.txt" <<CMAKE
cmake_minimum_required(VERSION 3.25)
project(py LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(eomc 0.2 REQUIRED)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG REQUIRED)
eomc_add_model(TARGET quarter_car MODEL $source/tests/data/models/quarter_car.toml PYTHON)
CMAKE
  cmake -S "$tmp/py" -B "$tmp/py/build" -DCMAKE_PREFIX_PATH="$tmp/prefix" -DPython_EXECUTABLE="$python" \
        -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >/dev/null
  cmake --build "$tmp/py/build" -j2 >/dev/null
  # Closed form: A's row of zs'' is [-ks/ms, ks/ms, -cs/ms, cs/ms] = [-64, 64, -4, 4].
  PYTHONPATH="$tmp/py/build/python" "$python" -c '
import numpy as np, quarter_car
s = quarter_car.System()
assert s.state_names == ["zs", "zu", "zs_dot", "zu_dot"], s.state_names
np.testing.assert_allclose(s.A[2], [-64.0, 64.0, -4.0, 4.0], rtol=1e-14)
s["ks"] = 32000.0
np.testing.assert_allclose(s.rhs(0.0, np.array([0.01, 0, 0, 0]), np.zeros(s.n_inputs))[2], -1.28, rtol=1e-14)
print("python module of the installed eomc_add_model: ok")
'
  # ... and `cmake --install` of that project puts the module beside the eomc package.
  cmake --install "$tmp/py/build" --prefix "$tmp/py/prefix" >/dev/null
  (cd "$tmp" && PYTHONPATH="$tmp/py/prefix/lib/python3/dist-packages" "$python" -c 'import quarter_car; assert quarter_car.System().n_states == 4') ||
    { echo "FAIL: the installed quarter_car module" >&2; exit 1; }
  echo "cmake --install of eomc_add_model(... PYTHON): <prefix>/lib/python3/dist-packages/quarter_car"

  # The manual route (docs/python-api.md, "Emitted solver modules"): eomc emit --python and one
  # compiler call against the installed headers and runtime library, nothing else.
  "$tmp/prefix/bin/eomc" emit "$source/tests/data/models/quarter_car.toml" -o "$tmp/manual" --python >/dev/null
  py_include=$("$python" -c 'import sysconfig; print(sysconfig.get_paths()["include"])')
  py_suffix=$("$python" -c 'import sysconfig; print(sysconfig.get_config_var("EXT_SUFFIX"))')
  c++ -O2 -std=c++20 -shared -fPIC -I"$py_include" -I"$tmp/prefix/include" -I/usr/include/eigen3 \
      "$tmp/manual/quarter_car.cpp" "$tmp/manual/quarter_car_python.cpp" -o "$tmp/manual/quarter_car$py_suffix" \
      "$tmp/prefix/lib/libeomc_runtime.a" -lfmt
  (cd "$tmp" && PYTHONPATH="$tmp/manual" "$python" -c '
import numpy as np, quarter_car
np.testing.assert_allclose(quarter_car.System().A[2], [-64.0, 64.0, -4.0, 4.0], rtol=1e-14)') ||
    { echo "FAIL: the quarter car module built by hand" >&2; exit 1; }
  echo "python module built by hand (eomc emit --python, c++): ok"
fi

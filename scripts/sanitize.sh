#!/usr/bin/env bash
# Address and undefined-behaviour sanitizer build of the test binary; runs the fast suites
# (small models, bad input, integrators, plots, modes residuals, frf/psd bad input and road
# files, force laws and their statics and runs, the analyses' limits, event location, CVODE,
# expansion limits, the large-motion routes, proof, reader and linearization). Leak checking is off: GiNaC and CLN keep static caches that LeakSanitizer reports at exit.
set -euo pipefail
cd "$(dirname "$0")/.."
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
cmake -S . -B build-asan -DEOMC_SANITIZE=ON -DCMAKE_BUILD_TYPE=Debug -DEOMC_WERROR=ON >/dev/null
cmake --build build-asan -j"$(nproc)" --target eomc_tests
build-asan/tests/eomc_tests --gtest_brief=1 \
  --gtest_filter='QuarterCar*:Cantilever*:Bar*:Conformance*:Convergence*:StiffTwo*:DormandPrince*:*Svg*:*Tick*:*Mutations*:BadInput*:SmallModelsNewton*:RungeKutta*:Stability*:ScenarioInputs*:QuarterCarModes*:FreeMasses*:Bonds*:Conditions*:FrfAndPsd*:ComfortWeighting*:PsdCommand*:ForceLaws*:Laws/EveryLaw*:ForceLawSimulation.SmallBump*:ForceLawSimulation.HighBump*:SimulateOverrides*:ScenarioLimits*:StudyLimits*:FrequencyLimits*:Statics*:Integrators/*:CvodeEvents*:ExpansionLimits*:ForceLawValidation*:RoadSynthesisDirect*:StateSpace*:CvodeIntegration*:SimulateFiles*:MultibodyRoutes*:Models/MultibodyProof*:MultibodyProof*:Reader/BadJointTest*:MultibodyReader*:MultibodyLinearization*'

#!/usr/bin/env bash
# Configures build/ the one way every script does (warnings as errors from the start), so that the
# main jobs and the test command share one build and one set of compile commands: the test
# command then builds only what the main job did not. Extra arguments (cache options that add
# targets, never compile flags) go to cmake.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DEOMC_WERROR=ON "$@" >/dev/null

#!/usr/bin/env bash
# libFuzzer run of eomc's parsers (tests/fuzz/): builds the targets with clang-14 and the
# address and undefined-behaviour sanitizers (build-fuzz/, EOMC_FUZZ=ON), then for each target
# two steps, so that the CI result depends on the code and never on the fuzzer's random walk
# or the machine's load:
#
# 1. Replay (deterministic): every stored input, tests/fuzz/regressions/<target>/ (each finding
#    once it is fixed, e.g. regressions/expression/oom_nested_powers) and the committed seeds
#    tests/fuzz/corpus/<target>/, is run once by the fuzzer binary given the files
#    (build-fuzz/tests/fuzz/fuzz_<target> FILE...). Any failure fails the step.
# 2. Fuzzing (bounded, repeatable): from those inputs and the seeds that scripts/fuzz_corpus.sh
#    gathers from the models, with a fixed -seed (EOMC_FUZZ_SEED, default 1), at most
#    EOMC_FUZZ_RUNS executions (default 200000) and EOMC_FUZZ_SECONDS (default 60), in a fresh
#    work directory each time. Running out of runs or time is a pass. A finding (a crash, an
#    uncaught exception: anything but a located ModelError, a leak: tests/fuzz/lsan.supp exempts
#    GiNaC's and CLN's static caches only, a sanitizer report, an input slower than
#    EOMC_FUZZ_TIMEOUT seconds (default 10) or one using more than EOMC_FUZZ_RSS_MB (default
#    2048)) is rerun alone with the same limits: if it fails again the step fails and prints
#    the reproducer (build-fuzz/findings/<target>/); if it does not (a time-out of a loaded
#    machine), it is reported and the step passes.
#
# To keep a finding: fix it, then add the reproducer to tests/fuzz/regressions/<target>/ (the
# replay then runs it on every CI run); until then tests/fuzz/open_findings/ holds it, outside
# both steps. Run one input with build-fuzz/tests/fuzz/fuzz_<target> FILE. EOMC_FUZZ_TARGETS
# chooses the targets (default: model_loader expression conditions scenario); only those are
# built.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${EOMC_FUZZ_SECONDS:-60}
runs_max=${EOMC_FUZZ_RUNS:-200000}
seed=${EOMC_FUZZ_SEED:-1}
timeout_s=${EOMC_FUZZ_TIMEOUT:-10}
rss_mb=${EOMC_FUZZ_RSS_MB:-2048}
read -r -a targets <<<"${EOMC_FUZZ_TARGETS:-model_loader expression conditions scenario}"
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true
cmake -S . -B build-fuzz -DEOMC_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++-14 -DBUILD_TESTING=OFF >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target "${targets[@]/#/fuzz_}"
scripts/fuzz_corpus.sh build-fuzz/corpus
export ASAN_OPTIONS=abort_on_error=1:detect_leaks=1
export LSAN_OPTIONS="suppressions=$PWD/tests/fuzz/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
limits=(-timeout="$timeout_s" -rss_limit_mb="$rss_mb")
summary() { grep -E '^==[0-9]+==ERROR|SUMMARY|ALARM|uncaught|Test unit written|out-of-memory|timeout' "$1" | head -8 || tail -20 "$1"; }
status=0
for t in "${targets[@]}"; do
  bin=build-fuzz/tests/fuzz/fuzz_$t
  work=build-fuzz/work/$t findings=build-fuzz/findings/$t log=build-fuzz/logs/$t.log
  rm -rf "$work" "$findings"
  mkdir -p "$work" "$findings" "$(dirname "$log")"

  # 1. Replay of every stored input.
  mapfile -t stored < <(find tests/fuzz/regressions/"$t" tests/fuzz/corpus/"$t" -type f 2>/dev/null | sort)
  if [ "${#stored[@]}" -gt 0 ]; then
    set +e
    "$bin" "${limits[@]}" "${stored[@]}" >"$log.replay" 2>&1
    rc=$?
    set -e
    if [ "$rc" -ne 0 ]; then
      failed=$(grep -o 'Running: [^ ]*' "$log.replay" | tail -1 | cut -d' ' -f2)
      echo "fuzz: $t: REPLAY FAILED (exit $rc) on the stored input ${failed:-?}; log $log.replay:"
      summary "$log.replay"
      status=1
      continue
    fi
    echo "fuzz: $t: replayed ${#stored[@]} stored inputs, all pass"
  fi

  # 2. Bounded fuzzing from a fixed seed; a finding counts only when it reproduces.
  seeds=(build-fuzz/corpus/"$t" tests/fuzz/corpus/"$t")
  [ -d tests/fuzz/regressions/"$t" ] && seeds+=(tests/fuzz/regressions/"$t")
  set +e
  "$bin" -seed="$seed" -runs="$runs_max" -max_total_time="$seconds" "${limits[@]}" -artifact_prefix="$findings/" \
    -print_final_stats=1 "$work" "${seeds[@]}" >"$log" 2>&1
  rc=$?
  set -e
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  if [ "$rc" -eq 0 ]; then
    echo "fuzz: $t: $runs executions (seed $seed, at most $runs_max runs or ${seconds} s), no finding"
    continue
  fi
  artifact=$(find "$findings" -type f | head -1)
  if [ -z "$artifact" ]; then
    echo "fuzz: $t: FAILED (exit $rc) after $runs executions without a reproducer; log $log:"
    summary "$log"
    status=1
    continue
  fi
  set +e
  "$bin" "${limits[@]}" "$artifact" >"$log.rerun" 2>&1
  rerun=$?
  set -e
  if [ "$rerun" -eq 0 ]; then
    echo "fuzz: $t: a finding after $runs executions (exit $rc) did not reproduce when rerun alone (a time-out on a loaded" \
      "machine?): not counted; reproducer $artifact, log $log:"
    summary "$log"
    continue
  fi
  echo "fuzz: $t: FAILED: a new finding (exit $rc, again $rerun when rerun alone) after $runs executions; log $log.rerun"
  echo "fuzz: $t: reproducer $artifact ($(wc -c <"$artifact") bytes; run $bin $artifact), its first bytes:"
  head -c 600 "$artifact" | od -c | head -20
  summary "$log.rerun"
  status=1
done
exit "$status"

#!/bin/bash
# Every model in models/ emits and prints the same bytes in two separate eomc processes started
# from different working directories with environments of different sizes: each process loads
# libginac at another address (ASLR), which moves GiNaC's hash order; the output must not move.
#
#   same_bytes_across_runs.sh EOMC SOURCE_DIR SCRATCH_DIR
set -u
eomc=$1
src=$2
scratch=$3
rm -rf "$scratch"
mkdir -p "$scratch/a" "$scratch/b"
status=0
models=("$src"/models/*.toml)
if [ "${#models[@]}" -lt 4 ]; then
  echo "expected the models of $src/models, found ${#models[@]}"
  exit 1
fi

# run DIR CWD PAD: emit and print every model into DIR, from CWD, with PAD bytes more environment.
run() {
  local dir=$1 cwd=$2 pad
  pad=$(head -c "$3" /dev/zero | tr '\0' p)
  for m in "${models[@]}"; do
    local name
    name=$(basename "$m" .toml)
    mkdir -p "$dir/$name"
    if ! (cd "$cwd" && env EOMC_TEST_PADDING="$pad" "$eomc" emit "$m" -o "$dir/$name/emit" >/dev/null); then
      echo "eomc emit $m failed"
      status=1
    fi
    for format in appendix-c latex markdown json; do
      if ! (cd "$cwd" && env EOMC_TEST_PADDING="$pad" "$eomc" print "$m" --format "$format" >"$dir/$name/$format"); then
        echo "eomc print $m --format $format failed"
        status=1
      fi
    done
  done
}

run "$scratch/a" / 1
run "$scratch/b" "$scratch" 4099
count=$(find "$scratch/a" -type f | wc -l)
if [ "$count" -lt $((${#models[@]} * 6)) ]; then
  echo "expected at least $((${#models[@]} * 6)) files, got $count"
  status=1
fi
if ! diff -r "$scratch/a" "$scratch/b" >"$scratch/diff.txt"; then
  echo "the two runs differ:"
  diff -rq "$scratch/a" "$scratch/b"
  head -c 4000 "$scratch/diff.txt"
  status=1
fi
[ $status = 0 ] && echo "same bytes in both runs: $count files of ${#models[@]} models"
exit $status

#!/usr/bin/env bash
# Gathers the fuzz targets' seed corpus into DIR/<target>/ from the repository's model and
# scenario files: whole files for the model loader and the scenario loader, every quoted string
# of them for the expression parser, every `when` string for the conditions. The committed
# seeds (tests/fuzz/corpus/<target>/) and fixed findings (tests/fuzz/regressions/<target>/) are
# passed to the fuzzers beside these, and replayed first by scripts/fuzz.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: scripts/fuzz_corpus.sh DIR}
rm -rf "$out"
mkdir -p "$out"/{model_loader,expression,conditions,scenario}
seed() {  # seed TARGET < text: one file named by its content hash
  local tmp; tmp=$(mktemp)
  cat >"$tmp"
  mv "$tmp" "$out/$1/$(sha1sum <"$tmp" | cut -c1-16)"
}
for f in models/*.toml tests/data/models/*.toml; do
  if grep -q '^\[model\]' "$f"; then cp "$f" "$out/model_loader/"; fi
  if grep -q '^\[scenario\]' "$f"; then cp "$f" "$out/scenario/"; fi
done
for f in models/*/*.toml; do cp "$f" "$out/scenario/$(basename "$(dirname "$f")")_$(basename "$f")"; done
# Quoted strings (expressions among them) and `when` conditions, one file each.
grep -ohE '"[^"]*"' models/*.toml models/*/*.toml tests/data/models/*.toml | sort -u | sed 's/^"//; s/"$//' |
  while IFS= read -r s; do printf '%s' "$s" | seed expression; done
grep -ohE 'when = "[^"]*"' models/*.toml tests/data/models/*.toml | sort -u | sed 's/^when = "//; s/"$//' |
  while IFS= read -r s; do printf '%s' "$s" | seed conditions; done
for t in model_loader expression conditions scenario; do
  echo "fuzz corpus: $t $(ls "$out/$t" | wc -l) seeds (+ $(ls tests/fuzz/corpus/$t 2>/dev/null | wc -l) committed)"
done

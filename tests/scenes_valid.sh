#!/usr/bin/env bash
# Every scene shipped under scenes/ is valid (read with the full schema by `predict`).
set -u
nlgran=$1
scenes=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
for f in "$scenes"/*/*.toml; do
  "$nlgran" predict "$f" --models local -o "$work/p.h5" --quiet 2>"$work/err" || { echo "FAIL $f: $(cat "$work/err")"; fail=1; }
done
[[ $fail == 0 ]] && echo "ok   $(ls "$scenes"/*/*.toml | wc -l) scenes"
exit $fail

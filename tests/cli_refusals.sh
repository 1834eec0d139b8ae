#!/usr/bin/env bash
# Bad input to `nlgran run` gives one line on stderr, a non-zero exit, and no output file.
set -u
nlgran=$1
data=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
check() {  # name, expected text, args...
  local name=$1 expect=$2
  shift 2
  "$nlgran" "$@" >"$work/out" 2>"$work/err"
  local rc=$? lines bad=0
  lines=$(wc -l <"$work/err")
  if [[ $rc -eq 0 ]]; then echo "FAIL $name: exit 0"; bad=1; fi
  if [[ $lines -ne 1 ]]; then echo "FAIL $name: $lines lines on stderr"; cat "$work/err"; bad=1; fi
  if ! grep -q -- "$expect" "$work/err"; then echo "FAIL $name: no '$expect' in: $(cat "$work/err")"; bad=1; fi
  if ls "$work"/*.h5* >/dev/null 2>&1; then echo "FAIL $name: output file left behind"; bad=1; fi
  if ((bad)); then fail=1; else echo "ok   $name: $(cat "$work/err")"; fi
}
check misspelt "did you mean 'friction'" run "$data/misspelt.toml" -o "$work/run.h5" --quiet
check range "out of range" run "$data/dt_too_large.toml" -o "$work/run.h5" --quiet
check walled "cannot be run yet" run "$data/psg_quick.toml" -o "$work/run.h5" --quiet
check broken "invalid TOML" run "$data/broken.toml" -o "$work/run.h5" --quiet
check missing_file "File does not exist" run "$data/does_not_exist.toml" -o "$work/run.h5"
check bad_threads "not in range 1 to 1024" run "$data/misspelt.toml" -o "$work/run.h5" --threads 0
check unknown_command "unknown command 'frobnicate'" frobnicate
check fit_not_hdf5 "not an HDF5 file" fit-local "$data/misspelt.toml" "$data/broken.toml"
exit $fail

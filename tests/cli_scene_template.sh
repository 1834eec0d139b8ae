#!/usr/bin/env bash
# nlgran scene --template GEOMETRY: for each geometry the template runs as it is (small sizes by
# --set), and uncommenting every commented-out key (its printed default) gives the same run, bit for
# bit: the defaults the template shows are the defaults the program uses. An unknown geometry is
# refused naming the choices (exit 2, nothing on standard output).
set -u
nlgran=$1 here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
small=(--set box.height=12 --set box.length=12 --set run.duration=4 --set run.warmup=2 --threads 1 -q)
for g in PS PSG PF IP; do
  "$nlgran" scene --template "$g" > "$work/$g.toml" || { echo "FAIL template $g"; fail=1; continue; }
  sed -E 's/^# ([a-zA-Z_0-9]+ = )/\1/' "$work/$g.toml" > "$work/$g-all.toml"
  n=$(grep -cE '^# [a-zA-Z_0-9]+ = ' "$work/$g.toml")
  "$nlgran" run "$work/$g.toml" -o "$work/$g.h5" "${small[@]}" 2>"$work/$g.err" || { echo "FAIL run of the $g template: $(cat "$work/$g.err")"; fail=1; continue; }
  "$nlgran" run "$work/$g-all.toml" -o "$work/$g-all.h5" "${small[@]}" 2>"$work/$g-all.err" ||
    { echo "FAIL run of the $g template with its $n defaults uncommented: $(cat "$work/$g-all.err")"; fail=1; continue; }
  # the scene text differs (that is the point); everything the run computed must not
  diffs=$(/usr/bin/python3 "$here/run_files_identical.py" "$work/$g.h5" "$work/$g-all.h5" | grep -v "attribute scene:" | grep -v " differences between ")
  if [[ -n $diffs ]]; then echo "FAIL $g: the printed defaults change the run: $diffs"; fail=1
  else echo "ok   $g: template runs; its $n printed defaults give the same run"; fi
done
out=$("$nlgran" scene --template nope 2>"$work/err"); rc=$?
if [[ $rc != 2 || -n $out ]] || ! grep -q "allowed: plane_shear" "$work/err"; then
  echo "FAIL unknown geometry: exit $rc, stdout '$out', stderr $(cat "$work/err")"; fail=1
else echo "ok   unknown geometry refused: $(cat "$work/err")"; fi
exit $fail

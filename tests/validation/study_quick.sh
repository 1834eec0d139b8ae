#!/usr/bin/env bash
# nlgran study on scenes/study-quick (every geometry, every figure; a few minutes on 2 cores):
# every figure and every claim there and finite (tests/study_check.py). The output stays in OUT.
set -u
nlgran=$1
out=$2
here=$(cd "$(dirname "$0")/.." && pwd)
set_dir=$here/../scenes/study-quick
mkdir -p "$(dirname "$out")"
start=$(date +%s)
"$nlgran" study "$set_dir" -o "$out" --jobs 2 || exit 1
echo "study-quick: $(( $(date +%s) - start )) s"
exec /usr/bin/python3 "$here/study_check.py" "$out" "$set_dir"

#!/usr/bin/env bash
# Validation (ctest -L validation): the PS series (P_w/E = 1e-3, H = L = 40, I = 0.001 ... 0.2,
# 20 strains each). Each run must reproduce the imposed I within 2% and <sigma_yy> = P_w within
# 1%; then mu(I) is fitted (nlgran fit-local) over the whole range by both laws, and by the linear
# law at I <= 0.02 (near yield). About 35 minutes on one core (I = 0.001 about 18 of them, 0.002
# about 9, measured with the other core busy; the other six 470 s).
set -eu
nlgran=$1
scenes=$2
out=$3
mkdir -p "$out"
fail=0
runs=()
for scene in "$scenes"/ps-H40-I*.toml; do
  name=$(basename "$scene" .toml)
  imposed=${name#ps-H40-I}
  "$nlgran" run "$scene" -o "$out/$name.h5" --quiet
  runs+=("$out/$name.h5")
  /usr/bin/python3 - "$out/$name.h5" "$imposed" <<'PY' || fail=1
import sys, h5py
f = h5py.File(sys.argv[1], "r")
imposed = float(sys.argv[2])
I, I_err = f["bulk/inertial_number"][()], f["bulk/inertial_number_err"][()]
s, s_err = f["bulk/sigma_yy"][()], f["bulk/sigma_yy_err"][()]
mu, mu_err = f["bulk/mu"][()], f["bulk/mu_err"][()]
ok_I = abs(I / imposed - 1) < 0.02
ok_s = abs(s - 1) < 0.01
print(f"{sys.argv[1]}: I = {I:.5g} +- {I_err:.2g} (imposed {imposed}, {100*(I/imposed-1):+.2f}%) "
      f"sigma_yy = {s:.4f} +- {s_err:.4f}  mu = {mu:.4f} +- {mu_err:.4f}  "
      f"{'ok' if ok_I and ok_s else 'FAIL'}")
sys.exit(0 if ok_I and ok_s else 1)
PY
done
"$nlgran" fit-local "${runs[@]}" -o "$out/fit-local.json"
"$nlgran" fit-local "${runs[@]}" --i-max 0.02 -o "$out/fit-local-low-I.json"
exit $fail

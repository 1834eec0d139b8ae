#!/usr/bin/env bash
# Results do not depend on the thread count beyond statistics: the quick PSG and PS on two threads
# against their one-thread references (tests/golden, made by the same code on one thread). For
# each profile of mu, I, vx_transport, phi, sigma_yy, z = |difference| / combined block error per
# strip, over the strips more than 2 d from a wall (the scores' wall margin: the layering at a rough
# wall has a memory longer than the blocks, phi there moved by up to 4.3 errors between thread counts
# and 7.6 between seeds): RMS of z at most 2 and no strip above 6. The scale is the measured scatter between seeds
# (quick PS, one thread, seeds 2 vs 3; two threads, seeds 2 vs 3): RMS z 0.37-1.26, largest z 3.5
# in I: the block errors of I in the quick PS understate the run-to-run scatter by about 1.3x
# (the shear profile wanders between strips more slowly than the 10 blocks). A thread-count bug
# (a race, a lost reduction) moves whole profiles by many errors.
set -u
nlgran=$1 scenes=$2 golden=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
for name in psg-H20 ps-H20-I0.05; do
  "$nlgran" run "$scenes/quick/$name.toml" -o "$work/$name.h5" --threads 2 -q 2>/dev/null || { echo "FAIL run $name"; fail=1; continue; }
  /usr/bin/python3 - "$golden/$name.h5" "$work/$name.h5" "$name" <<'PY' || fail=1
import sys, h5py, numpy as np
a, b, name = h5py.File(sys.argv[1], "r"), h5py.File(sys.argv[2], "r"), sys.argv[3]
assert a["run"].attrs["threads"] == 1 and b["run"].attrs["threads"] == 2
bad = False
for q in ("mu", "inertial_number", "vx_transport", "phi", "sigma_yy"):
    yy = a["profiles/y"][:]
    top = yy[-1] + 0.5 * (yy[1] - yy[0])
    keep = (yy > 2) & (yy < top - 2) if a.attrs["geometry"] != "plane_shear" else np.ones(len(yy), bool)
    x, y = a["profiles/" + q][:][keep], b["profiles/" + q][:][keep]
    e = np.hypot(a["profiles/" + q + "_err"][:][keep], b["profiles/" + q + "_err"][:][keep])
    z = np.abs(x - y) / np.where(e > 0, e, np.inf)
    rms = float(np.sqrt(np.mean(z[np.isfinite(z)] ** 2)))
    ok = rms <= 2 and np.all(z[np.isfinite(z)] <= 6)
    identical = np.array_equal(x, y)
    print(f"{'ok  ' if ok else 'FAIL'} {name} {q:16s} 1 vs 2 threads: RMS |diff|/err {rms:.2f}, largest {np.max(z):.2f} "
          f"({len(z)} strips){' (bitwise identical)' if identical else ''}")
    bad = bad or not ok
sys.exit(1 if bad else 0)
PY
done
exit $fail

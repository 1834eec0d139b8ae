#!/usr/bin/python3
"""Do the error bars of a run hold? Runs of one flow that differ only in their seed are compared
strip by strip: z = (value - mean over seeds) / error * sqrt(N / (N - 1)) (the factor undoes the
mean's own share of the scatter, so z has unit variance when the errors are right), pooled over
strips and seeds; the RMS of z should be near 1 for each of mu, I and D. Strips within 2 d of a
wall and strips without a finite value and positive error in every run are left out.

usage: error_bars.py OUT.json LO HI FLOW:RUN.h5,RUN.h5,... ...
Exits 1 when an RMS is outside [LO, HI].
"""
import json
import sys

import h5py
import numpy as np

out_path, lo, hi = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
quantities = [("mu", "mu"), ("inertial_number", "I"), ("diffusivity", "D")]
result = []
failed = []
for arg in sys.argv[4:]:
    flow, paths = arg.split(":", 1)
    runs = []
    for path in paths.split(","):
        with h5py.File(path, "r") as f:
            p = {k: f["profiles"][k][()] for k in f["profiles"]}
            geometry = f.attrs["geometry"]
            walled = (geometry.decode() if isinstance(geometry, bytes) else geometry) != "plane_shear"
        runs.append(p)
    n = len(runs)
    y = runs[0]["y"]
    if any(len(r["y"]) != len(y) for r in runs):
        sys.exit(f"{flow}: the runs have different strips")
    top = y[-1] + 0.5 * (y[1] - y[0])
    keep = (y > 2.0) & (y < top - 2.0) if walled else np.ones(len(y), bool)
    entry = dict(flow=flow, seeds=n, strips=int(keep.sum()), rms={}, strips_used={})
    for column, label in quantities:
        v = np.array([r[column] for r in runs])
        e = np.array([r[column + "_err"] for r in runs])
        ok = keep & np.all(np.isfinite(v) & np.isfinite(e) & (e > 0), axis=0)
        z = (v[:, ok] - v[:, ok].mean(axis=0)) / e[:, ok] * np.sqrt(n / (n - 1))
        rms = float(np.sqrt(np.mean(z**2))) if z.size else None
        entry["rms"][label] = rms
        entry["strips_used"][label] = int(ok.sum())
        if rms is None or not (lo <= rms <= hi):
            failed.append(f"{flow} {label}: RMS z = {rms}")
    result.append(entry)

json.dump(dict(range=[lo, hi], flows=result), open(out_path, "w"), indent=1)
print("| flow | seeds | strips (mu / I / D) | RMS z mu | RMS z I | RMS z D |")
print("|---|---|---|---|---|---|")
for r in result:
    s = r["strips_used"]
    print(f"| {r['flow']} | {r['seeds']} | {s['mu']} / {s['I']} / {s['D']} | "
          + " | ".join(f"{r['rms'][q]:.2f}" if r["rms"][q] is not None else "-" for q in ("mu", "I", "D")) + " |")
print(("FAIL " + "; ".join(failed)) if failed else f"ok   every RMS z within [{lo}, {hi}]")
sys.exit(1 if failed else 0)

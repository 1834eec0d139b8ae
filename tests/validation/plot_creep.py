#!/usr/bin/python3
"""I(y) of walled runs from the transport velocity (the run file's inertial_number, with its error)
beside what the central difference of the grain-weighted sampled velocities (the run file's vx
column) gives on the same run: the estimator before and after, on the same trajectories.
Open red markers: strips whose shear rate has the sign of sigma_xy (shearing against the stress).

usage: plot_creep.py OUT.png MU_S TITLE:RUN.h5 ...
"""
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

out, mu_s = sys.argv[1], float(sys.argv[2])
runs = sys.argv[3:]
fig, axes = plt.subplots(1, len(runs), figsize=(6.2 * len(runs), 6), squeeze=False)
for ax, arg in zip(axes[0], runs):
    title, path = arg.split(":", 1)
    with h5py.File(path, "r") as f:
        p = {k: f["profiles"][k][()] for k in f["profiles"]}
    y, I, Ie, mu, sxy, syy, vx = (p[k] for k in ("y", "inertial_number", "inertial_number_err", "mu", "sigma_xy", "sigma_yy", "vx"))
    w = y[1] - y[0]
    old = np.full_like(vx, np.nan)
    old[1:-1] = (vx[2:] - vx[:-2]) / (2 * w)
    rate = p["shear_rate"]
    good = np.sign(rate) != np.sign(sxy)
    ax.errorbar(I[good], y[good], xerr=Ie[good], fmt="o", color="tab:blue", ms=4, label="transport velocity (nlgran)")
    ax.plot(I[~good], y[~good], "o", color="red", mfc="none", ms=7)
    I_old = np.abs(old) / np.sqrt(syy)
    og = np.sign(old) != np.sign(sxy)
    ax.plot(I_old[og], y[og], "s", color="0.55", ms=4, label="sampled grain velocities, central difference")
    ax.plot(I_old[~og], y[~og], "s", color="red", mfc="none", ms=7, label="shearing against the stress")
    below = mu < mu_s
    ax.fill_betweenx(y, 1e-7, 1, where=below, color="0.92", step="mid", label=f"μ < μ_s = {mu_s}")
    ax.set_xscale("log")
    ax.set_xlim(1e-6, 1)
    ax.set_xlabel("inertial number I")
    ax.set_ylabel("y / d (from the bottom wall line)")
    ax.set_title(title)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8, loc="lower left" if "PF" in title else "upper left")
fig.tight_layout()
fig.savefig(out, dpi=110)

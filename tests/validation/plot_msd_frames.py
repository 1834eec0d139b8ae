#!/usr/bin/python3
"""MSD curves of two runs side by side (a flow in the lab and the breathing frames, or two flows),
as the study draws them (Delta^2/d^2 against t/t_i, coloured by mu, grey below yield), with their
local exponents alpha(t) underneath.

usage: plot_msd_frames.py RUN1.h5 LABEL1 RUN2.h5 LABEL2 MU_S OUT.png [TITLE]
"""
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

path1, label1, path2, label2 = sys.argv[1:5]
mu_s, out = float(sys.argv[5]), sys.argv[6]
title = sys.argv[7] if len(sys.argv) > 7 else ""

fig, axes = plt.subplots(2, 2, figsize=(10, 7.5), sharex=True, gridspec_kw={"height_ratios": [3, 2]})
cmap = plt.get_cmap("viridis")
for col, (path, frame) in enumerate([(path1, label1), (path2, label2)]):
    with h5py.File(path, "r") as f:
        t = f["msd/t"][()]
        value = f["msd/value"][()]
        alpha = f["msd/alpha"][()]
        mu = f["profiles/mu"][()]
        y = f["profiles/y"][()]
        trusted = f["profiles/msd_trusted_until"][()]
        caged = f["profiles/caged"][()]
    above = mu > mu_s
    mu_hi = max(mu.max(), mu_s + 1e-3)
    for s in range(1, len(y) - 1, 2):  # every other strip, away from the walls
        keep = t <= trusted[s]
        if above[s]:
            color = cmap(0.15 + 0.8 * (mu[s] - mu_s) / (mu_hi - mu_s))
        else:
            color = str(0.75 - 0.5 * (mu_s - mu[s]) / max(mu_s - mu.min(), 1e-6))
        lw = 2.2 if caged[s] else 1.0
        axes[0, col].loglog(t[keep], value[s][keep], color=color, lw=lw)
        axes[1, col].semilogx(t[keep], alpha[s][keep], color=color, lw=lw)
    axes[0, col].set_title(f"{frame}")
    axes[1, col].axhline(1.0, color="k", lw=0.6, ls="--")
    axes[1, col].axhline(0.5, color="r", lw=0.6, ls=":")
    axes[1, col].set_ylim(0, 2.2)
    axes[1, col].set_xlabel("t / t_i")
    axes[0, col].grid(True, which="major", lw=0.3)
    axes[1, col].grid(True, which="major", lw=0.3)
axes[0, 0].set_ylabel("MSD  Δ²/d²")
axes[1, 0].set_ylabel("α = d ln Δ² / d ln t")
sm = plt.cm.ScalarMappable(cmap=cmap, norm=plt.Normalize(mu_s, mu_hi))
fig.colorbar(sm, ax=axes[0, :], label="μ above yield (grey: below, darker = deeper)", shrink=0.9)
fig.suptitle(title + f"  (μ_s = {mu_s}; every other strip; curves end a tenth of the run in; "
             "thick = caged; red dotted: α = 0.5)", fontsize=9)
fig.savefig(out, dpi=110)
print(out)

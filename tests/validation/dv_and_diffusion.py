#!/usr/bin/python3
"""Velocity fluctuations and diffusivity against the local inertial number: plane shear (whole
cell, one point per run, marked by box size) and the strips of walled flows (above / below yield,
strips more than 2 d from a wall). Answers whether a low D/(dv d) in a walled flow comes from
dv or from D: dv / sqrt(sigma_yy) and D / (d^2 shear rate) against I, each set beside PS.

usage: dv_and_diffusion.py MU_S OUT.png OUT.json PS:LABEL:RUN.h5 ... WALLED:LABEL:RUN.h5 ...
"""
import json
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

mu_s = float(sys.argv[1])
png, out_json = sys.argv[2], sys.argv[3]
ps, walled = [], []
for arg in sys.argv[4:]:
    kind, label, path = arg.split(":", 2)
    with h5py.File(path, "r") as f:
        if kind == "PS":
            b = f["bulk"]
            ps.append(dict(label=label, I=float(b["inertial_number"][()]), dv=float(b["dv"][()]),
                           p=float(b["sigma_yy"][()]), D=float(b["diffusivity"][()]), De=float(b["diffusivity_err"][()]),
                           rate=abs(float(b["shear_rate"][()]))))
        else:
            p = {k: f["profiles"][k][()] for k in f["profiles"]}
            y = p["y"]
            top = y[-1] + 0.5 * (y[1] - y[0])
            keep = (y > 2.0) & (y < top - 2.0) & np.isfinite(p["diffusivity"]) & (np.abs(p["shear_rate"]) > 0)
            walled.append(dict(label=label, I=p["inertial_number"][keep], dv=p["dv"][keep], p=p["sigma_yy"][keep],
                               D=p["diffusivity"][keep], rate=np.abs(p["shear_rate"][keep]), mu=p["mu"][keep]))

fig, ax = plt.subplots(1, 3, figsize=(15, 4.6))
markers = {"20": "v", "30": "^", "40": "o", "60": "s", "80": "D"}
for r in ps:
    size = r["label"].split("H=")[1] if "H=" in r["label"] else "40"
    kw = dict(color="k", marker=markers.get(size, "o"), ls="none", ms=7, mfc="none")
    ax[0].plot(r["I"], r["dv"] / np.sqrt(r["p"]), **kw)
    ax[1].plot(r["I"], r["D"] / (r["rate"]), **kw)
    ax[2].plot(r["I"], r["D"] / r["dv"], **kw)
for size, m in markers.items():
    if any(r["label"] == "H=" + size for r in ps):
        ax[0].plot([], [], color="k", marker=m, ls="none", mfc="none", label=f"PS H = L = {size} (whole cell)")
colours = ["tab:blue", "tab:red", "tab:green", "tab:purple"]
summary = []
for c, w in zip(colours, walled):
    for sel, fill, name in [(w["mu"] > mu_s, c, "above yield"), (w["mu"] <= mu_s, "none", "below yield")]:
        if not sel.any():
            continue
        kw = dict(color=c, marker="o", ls="none", ms=5, mfc=fill)
        ax[0].plot(w["I"][sel], w["dv"][sel] / np.sqrt(w["p"][sel]), label=f"{w['label']} strips, {name}", **kw)
        ax[1].plot(w["I"][sel], w["D"][sel] / w["rate"][sel], **kw)
        ax[2].plot(w["I"][sel], w["D"][sel] / w["dv"][sel], **kw)
    above = w["mu"] > mu_s
    summary.append(dict(flow=w["label"], strips_above=int(above.sum()),
                        D_over_dv_d_above=float(np.median(w["D"][above] / w["dv"][above])) if above.any() else None,
                        D_over_d2_rate_above=float(np.median(w["D"][above] / w["rate"][above])) if above.any() else None,
                        dv_over_sqrt_p_above=float(np.median(w["dv"][above] / np.sqrt(w["p"][above]))) if above.any() else None,
                        I_above=float(np.median(w["I"][above])) if above.any() else None))
for a, t in zip(ax, ["velocity fluctuation  δv / sqrt(σ_yy/ρ)", "D / (d² |γ̇|)", "D / (δv d)"]):
    a.set_xscale("log")
    a.set_xlabel("local inertial number I")
    a.set_title(t)
    a.grid(alpha=0.3, which="both")
ax[0].set_yscale("log")
ax[1].set_yscale("log")
ax[2].axhspan(0.07, 0.13, color="0.85", zorder=0, label="0.10 ± 0.03")
ax[2].legend(loc="lower right", fontsize=8)
ax[0].legend(fontsize=8, loc="lower right")
fig.tight_layout()
fig.savefig(png, dpi=110)
json.dump(dict(mu_s=mu_s, plane_shear=ps, walled=summary), open(out_json, "w"), indent=1)
print("| run | I | δv/√σ_yy | D/(d²γ̇) | D/(δv d) |")
print("|---|---|---|---|---|")
for r in sorted(ps, key=lambda r: (r["I"], r["label"])):
    print(f"| {r['label']} | {r['I']:.4f} | {r['dv'] / np.sqrt(r['p']):.4f} | {r['D'] / r['rate']:.3f} | {r['D'] / r['dv']:.3f} |")
for s in summary:
    if s["strips_above"]:
        print(f"| {s['flow']}, {s['strips_above']} strips above yield (medians) | {s['I_above']:.4f} | "
              f"{s['dv_over_sqrt_p_above']:.4f} | {s['D_over_d2_rate_above']:.3f} | {s['D_over_dv_d_above']:.3f} |")

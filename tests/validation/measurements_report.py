#!/usr/bin/python3
"""The study's findings as measured on a set of walled runs (the run files' own columns; nothing
is recomputed here): caging verdicts and their agreement between runs of one flow, caged
fractions clearly above and below yield, mu_0 from caging, the onset of diffusion as a strain,
D / (dv d) above yield and D / (d^2 shear rate) everywhere, and steadiness.

usage: measurements_report.py MU_S OUT.json FLOW:LABEL:RUN.h5 ...
Runs with the same FLOW are compared strip by strip (nearest y) for the verdict agreement.
Strips within 2 d of a wall are left out; "clearly" above or below yield: |mu - mu_s| > 0.01.
"""
import json
import sys

import h5py
import numpy as np

mu_s = float(sys.argv[1])
out_path = sys.argv[2]
runs = []
for arg in sys.argv[3:]:
    flow, label, path = arg.split(":", 2)
    with h5py.File(path, "r") as f:
        p = {k: f["profiles"][k][()] for k in f["profiles"]}
        steady = bool(f["steadiness"].attrs["steady"]) if "steadiness" in f else None
        measured = float(f["run"].attrs["measured_time"])
    y = p["y"]
    top = y[-1] + 0.5 * (y[1] - y[0])
    keep = (y > 2.0) & (y < top - 2.0)
    runs.append(dict(flow=flow, label=label, path=path, p=p, keep=keep, steady=steady, measured=measured))


def finite(v):
    return v[np.isfinite(v)]


def median_range(v):
    v = finite(np.asarray(v, dtype=float))
    if len(v) == 0:
        return None
    return dict(median=float(np.median(v)), p10=float(np.percentile(v, 10)), p90=float(np.percentile(v, 90)), n=int(len(v)))


def logistic_mu0(mu, caged, rng):
    """mu where P(caged) = 1/2 for P = 1 / (1 + exp((mu - mu0) / w)), maximum likelihood on a grid,
    with a bootstrap error; None when the verdicts do not change with mu."""
    mu, caged = np.asarray(mu), np.asarray(caged, dtype=float)
    if caged.min() == caged.max():
        return None

    def fit(m, c):
        best, arg = -np.inf, None
        for m0 in np.linspace(m.min() - 0.02, m.max() + 0.02, 161):
            for w in (0.001, 0.002, 0.004, 0.008, 0.016):
                pr = np.clip(1 / (1 + np.exp((m - m0) / w)), 1e-9, 1 - 1e-9)
                ll = np.sum(c * np.log(pr) + (1 - c) * np.log(1 - pr))
                if ll > best:
                    best, arg = ll, m0
        return arg

    m0 = fit(mu, caged)
    boot = []
    for _ in range(200):
        i = rng.integers(0, len(mu), len(mu))
        if caged[i].min() != caged[i].max():
            boot.append(fit(mu[i], caged[i]))
    return dict(mu0=float(m0), err=float(np.std(boot)) if boot else None, strips=int(len(mu)))


rng = np.random.default_rng(1)
report = dict(mu_s=mu_s, runs=[], agreement=[])
for r in runs:
    p, keep = r["p"], r["keep"]
    mu, caged = p["mu"][keep], p["caged"][keep] > 0.5
    below, above = mu < mu_s - 0.01, mu > mu_s + 0.01
    dv, D, gdot = p["dv"][keep], p["diffusivity"][keep], np.abs(p["shear_rate"][keep])
    onset = p["diffusion_onset_strain"][keep]
    entry = dict(
        flow=r["flow"], label=r["label"], run=r["path"], measured_time=r["measured"], steady=r["steady"],
        strips=int(keep.sum()), strips_below=int(below.sum()), strips_above=int(above.sum()),
        caged_below=int((caged & below).sum()), caged_above=int((caged & above).sum()),
        caged_fraction_below=float((caged & below).sum() / max(1, below.sum())),
        caged_fraction_above=float((caged & above).sum() / max(1, above.sum())),
        alpha_min_below=median_range(p["alpha_min"][keep][below]),
        alpha_min_above=median_range(p["alpha_min"][keep][above]),
        onset_strain_below=median_range(onset[below]), onset_strain_above=median_range(onset[above]),
        D_over_dv_d_above=median_range((D / dv)[above]),
        D_over_d2_shear_rate=median_range(D / gdot),
        dv_over_shear_rate_d_above=median_range((dv / gdot)[above]),
        mu0_from_caging=logistic_mu0(mu, caged, rng),
    )
    report["runs"].append(entry)

# verdict agreement between runs of one flow
for i in range(len(runs)):
    for j in range(i + 1, len(runs)):
        a, b = runs[i], runs[j]
        if a["flow"] != b["flow"]:
            continue
        ya, yb = a["p"]["y"], b["p"]["y"]
        same, n = 0, 0
        for k in np.nonzero(a["keep"])[0]:
            m = int(np.argmin(np.abs(yb - ya[k])))
            if not b["keep"][m] or abs(yb[m] - ya[k]) > 0.5:
                continue
            n += 1
            same += (a["p"]["caged"][k] > 0.5) == (b["p"]["caged"][m] > 0.5)
        report["agreement"].append(dict(flow=a["flow"], runs=[a["label"], b["label"]], strips=n,
                                        same_verdict=float(same / max(1, n))))

with open(out_path, "w") as f:
    json.dump(report, f, indent=1)


def fmt(d, key="median"):
    return "–" if d is None else f"{d[key]:.3g} [{d['p10']:.3g}, {d['p90']:.3g}]"


print("| flow | run | steady | strips below / above | caged below | caged above | α_min below | "
      "onset tγ̇ below | onset tγ̇ above | D/(δv d) above | D/(d²γ̇) | μ₀ from caging |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|")
for e in report["runs"]:
    m0 = e["mu0_from_caging"]
    m0_text = "none" if m0 is None else "%.3f ± %s" % (m0["mu0"], "?" if m0["err"] is None else "%.3f" % m0["err"])
    print(f"| {e['flow']} | {e['label']} | {e['steady']} | {e['strips_below']} / {e['strips_above']} | "
          f"{e['caged_below']} ({100 * e['caged_fraction_below']:.0f}%) | {e['caged_above']} | "
          f"{fmt(e['alpha_min_below'])} | {fmt(e['onset_strain_below'])} | {fmt(e['onset_strain_above'])} | "
          f"{fmt(e['D_over_dv_d_above'])} | {fmt(e['D_over_d2_shear_rate'])} | "
          f"{m0_text} |")
print()
for a in report["agreement"]:
    print(f"- {a['flow']}: {a['runs'][0]} against {a['runs'][1]}: the same caged/not-caged verdict in "
          f"{100 * a['same_verdict']:.0f}% of {a['strips']} strips")

#!/usr/bin/python3
"""The stopping height H_stop(theta) of the inclined plane by DEM and by the non-local models, and
the flow rule of thicker layers.

DEM: bisection on the layer's thickness H at each angle.
A layer of thickness H (L = 16 d, k_n/(rho g d) = 20000, the study's grains) flows for 60 sqrt(d/g)
at theta + 6 degrees (drive.start_angle), then is set to theta. It has stopped when its kinetic
energy per grain has fallen below 1e-6 m g d (mean speed ~ 1e-3 sqrt(g d)) within 300 sqrt(d/g)
of the switch; otherwise it flows. Whether a layer near H_stop stops depends on its grains: at
19 degrees and H = 13.25 d, 2 of 11 seeds stopped (3 of 11 with the engine before the walled flows'
rebuild bound), and one seed's bisection gave 15.6 d in one version and 11.8 in another. So each
thickness is run with SEEDS seeds and counts as stopped when most of them stop: H_stop(theta) is
where half of the layers stop, between the thickest stopped and the thinnest flowing thickness of
a bisection over [2, 32] d to a bracket of 1 d (or the bound it passed). As a check on the
bracket, a logistic law P(stop | H) = 1 / (1 + exp((H - H_50) / w)) is fitted by maximum
likelihood to every seed of every thickness tried (logistic_h_stop): H_50 with its 68% interval
(where the profile log-likelihood is within 1/2 of its maximum) and the width w.

Models: `nlgran predict` on the same layer's statics (mu = tan theta, sigma_yy = phi cos theta
(H - y); the local law fitted to this material: jop, mu_s = 0.2641, mu_2 = 0.844, I_0 = 0.387; g = 0
(I = 0) at the base, zero gradient at the free surface): ngf-dynamic and gradient have the
steady state g = 0 (I = 0) only, below their stopping height, and a flowing one above it. Bisection
on H to 0.01 d of where the steady state stops being zero, for the scene defaults A = 0.8,
nu = 0.64 and for A = 0.62 (fitted to PSG H = 30), nu = A^2.

Flow rule: layers of 2, 3 and 4 H_stop(theta) flow for 1500 sqrt(d/g) at theta; the depth-averaged
velocity u = mean v_x over the last 300 sqrt(d/g) (steady when within 5% of the 300 before),
against Pouliquen's u / sqrt(g H) = beta H / H_stop (beta fitted through the origin over the
steady layers).

usage: inclined_hstop.py NLGRAN OUT_DIR [ANGLE ...]   (writes OUT_DIR/hstop.json and hstop.md)
"""
import json
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

import h5py
import numpy as np

START_EXTRA, START_TIME, TEST_TIME, THRESHOLD = 6.0, 60.0, 300.0, 1e-6
RULE_TIME, RULE_WINDOW = 1500.0, 300.0
H_LO, H_HI, BRACKET = 2.0, 32.0, 1.0
SEEDS = 5  # per thickness; stopped when more than half stop


def run_once(nlgran, scene, out):
    """Run the scene unless a finished run file of it is there (a rerun after an interruption)."""
    if os.path.exists(out):
        return
    subprocess.run([nlgran, "run", scene, "-o", out, "--threads", "1", "--quiet"], check=True)


def stopped_seed(nlgran, work, theta, H, seed):
    name = f"ip-{theta:g}-{H:.3f}-s{seed}"
    scene = os.path.join(work, name + ".toml")
    with open(scene, "w") as f:
        f.write(f"""geometry = "inclined_plane"
name = "{name}"
seed = {seed}
[grains]
stiffness = 20000.0
[box]
height = {H:.6f}
length = 16.0
[drive]
angle = {theta}
start_angle = {theta + START_EXTRA}
start_time = {START_TIME}
[run]
warmup = 0.0
duration = {START_TIME + TEST_TIME}
[measure]
msd_origins = 4
""")
    out = os.path.join(work, name + ".h5")
    run_once(nlgran, scene, out)
    with h5py.File(out, "r") as f:
        grains = int(f["run"].attrs["grains"])
        wall = float(f["run"].attrs["wall_seconds"])
        ke = f["series/kinetic_energy"][()] / grains
        t = f["series/t"][()]
    t = t - t[0]
    mass = np.pi / 4 * (1 + 0.2 ** 2 / 3)  # mean disk mass, rho = 1
    end = ke[t > t[-1] - 10].mean() / mass
    flowing_start = ke[(t > START_TIME - 10) & (t < START_TIME)].mean() / mass
    return {"seed": seed, "stopped": bool(end < THRESHOLD), "kinetic_energy_end": float(end),
            "kinetic_energy_at_start_angle": float(flowing_start), "grains": grains, "wall_seconds": round(wall, 1)}


def stopped(nlgran, work, theta, H):
    """Whether most of SEEDS layers of thickness H stop (run two at a time), and their records."""
    with ThreadPoolExecutor(max_workers=2) as pool:
        seeds = list(pool.map(lambda k: stopped_seed(nlgran, work, theta, H, k), range(1, SEEDS + 1)))
    count = sum(r["stopped"] for r in seeds)
    most = 2 * count > SEEDS
    return most, {"H": H, "stopped": most, "stopped_seeds": count, "seeds": seeds,
                  "wall_seconds": round(sum(r["wall_seconds"] for r in seeds), 1)}


def logistic_h_stop(H, stopped, seeds):
    """Maximum-likelihood fit of P(stop | H) = 1 / (1 + exp((H - H_50) / w)) to `stopped` of
    `seeds` layers at each thickness H: {"h50", "width", "h50_lo", "h50_hi"} (68% interval of H_50
    from the profile log-likelihood), or None unless some layer stops and some layer flows. On a
    grid (H_50 every 0.005 d over the thicknesses tried, w log-spaced over 0.01-10 d), so that it
    needs numpy only and has no starting point to depend on."""
    H, k, n = (np.asarray(v, dtype=float) for v in (H, stopped, seeds))
    if not (k > 0).any() or not (k < n).any():
        return None
    h50 = np.arange(H.min(), H.max() + 0.0025, 0.005)
    width = np.geomspace(0.01, 10.0, 400)
    profile, best_width = np.empty(len(h50)), np.empty(len(h50))
    for a, h in enumerate(h50):  # one H_50 at a time: the whole grid at once would take ~1 GB
        z = (H[None, :] - h) / width[:, None]
        loglik = (k * -np.logaddexp(0.0, z) + (n - k) * (z - np.logaddexp(0.0, z))).sum(axis=1)
        profile[a], best_width[a] = loglik.max(), width[np.argmax(loglik)]
    best = int(np.argmax(profile))
    inside = h50[profile >= profile[best] - 0.5]
    return {"h50": float(h50[best]), "width": float(best_width[best]),
            "h50_lo": float(inside.min()), "h50_hi": float(inside.max())}


def h_stop(nlgran, work, theta):
    lo, hi, runs = H_LO, H_HI, []
    s, r = stopped(nlgran, work, theta, lo)
    runs.append(r)
    if not s:
        return {"angle": theta, "h_stop_below": lo, "runs": runs}
    s, r = stopped(nlgran, work, theta, hi)
    runs.append(r)
    if s:
        return {"angle": theta, "h_stop_above": hi, "runs": runs}
    while hi - lo > BRACKET:
        mid = 0.5 * (lo + hi)
        s, r = stopped(nlgran, work, theta, mid)
        runs.append(r)
        lo, hi = (mid, hi) if s else (lo, mid)
    return {"angle": theta, "h_stop": 0.5 * (lo + hi), "h_stop_err": 0.5 * (hi - lo), "stopped_at": lo,
            "flowing_at": hi, "runs": runs}


MODEL = """[model]
local_law = "jop"
mu_s = 0.2641
mu_2 = 0.844
I_0 = 0.387
wall_bc = "zero"
surface_bc = "neumann"
A = {A}
nu = {nu}
grid = 400
"""


def model_flows(nlgran, work, model, theta, H, A, nu):
    scene = os.path.join(work, f"model-{model}-{theta:g}.toml")
    with open(scene, "w") as f:
        f.write(f'geometry = "inclined_plane"\nname = "m"\n[box]\nheight = {H:.6f}\nlength = 16.0\n'
                f'[drive]\nangle = {theta}\n' + MODEL.format(A=A, nu=nu))
    out = scene[:-5] + ".h5"
    subprocess.run([nlgran, "predict", scene, "--models", model, "-o", out, "--quiet"], check=True)
    with h5py.File(out, "r") as f:
        return float(np.max(f[f"models/{model}/inertial_number"][()])) > 0


def model_h_stop(nlgran, work, model, theta, A, nu):
    lo, hi = 1.0, 200.0  # box.height >= 1
    if model_flows(nlgran, work, model, theta, lo, A, nu) or not model_flows(nlgran, work, model, theta, hi, A, nu):
        return None
    while hi - lo > 0.01:
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if model_flows(nlgran, work, model, theta, mid, A, nu) else (mid, hi)
    return 0.5 * (lo + hi)


def flow_rule(nlgran, work, theta, h_stop):
    rows = []
    for factor in (2.0, 3.0, 4.0):
        H = factor * h_stop
        name = f"rule-{theta:g}-{factor:g}"
        scene = os.path.join(work, name + ".toml")
        with open(scene, "w") as f:
            f.write(f'geometry = "inclined_plane"\nname = "{name}"\nseed = 1\n[grains]\nstiffness = 20000.0\n'
                    f'[box]\nheight = {H:.4f}\nlength = 16.0\n[drive]\nangle = {theta}\n'
                    f'[run]\nwarmup = 0.0\nduration = {RULE_TIME}\n[measure]\nmsd_origins = 4\n')
        out = os.path.join(work, name + ".h5")
        run_once(nlgran, scene, out)
        with h5py.File(out, "r") as f:
            wall = float(f["run"].attrs["wall_seconds"])
            t = f["series/t"][()]
            vx = f["series/mean_vx"][()]
            late = t > t[-1] - RULE_WINDOW
            u, u_err = float(vx[late].mean()), float(vx[late].std())
            first = float(vx[(t > t[-1] - 2 * RULE_WINDOW) & (t <= t[-1] - RULE_WINDOW)].mean())
        rows.append({"angle": theta, "H": H, "H_over_H_stop": factor, "u": u, "u_spread": u_err,
                     "u_previous_window": first, "steady": bool(abs(u - first) < 0.05 * u), "froude": u / np.sqrt(H), "wall_seconds": round(wall, 1)})
    return rows


def main():
    nlgran, out_dir = sys.argv[1], sys.argv[2]
    angles = [float(a) for a in sys.argv[3:]] or [19.0, 21.0, 24.0]
    work = os.path.join(out_dir, "runs")
    os.makedirs(work, exist_ok=True)
    results = [h_stop(nlgran, work, a) for a in angles]
    for r in results:
        r["logistic"] = logistic_h_stop([x["H"] for x in r["runs"]], [x["stopped_seeds"] for x in r["runs"]],
                                        [len(x["seeds"]) for x in r["runs"]])
    models = []
    for r in results:
        for model in ("ngf-dynamic", "gradient"):
            for A in (0.8, 0.62):
                nu = 0.64 if A == 0.8 else A * A
                models.append({"angle": r["angle"], "model": model, "A": A, "nu": nu,
                               "h_stop": model_h_stop(nlgran, work, model, r["angle"], A, nu)})
    flowing = [r for r in results if "h_stop" in r]
    with ThreadPoolExecutor(max_workers=2) as pool:
        rule = sum(pool.map(lambda r: flow_rule(nlgran, work, r["angle"], r["h_stop"]), flowing), [])
    steady_rule = [r for r in rule if r["steady"]]
    x = np.array([r["H_over_H_stop"] for r in steady_rule]); y = np.array([r["froude"] for r in steady_rule])
    beta = float((x * y).sum() / (x * x).sum()) if len(x) else float("nan")
    rms = float(np.sqrt(((y - beta * x) ** 2).mean()) / y.mean()) if len(x) else float("nan")
    with open(os.path.join(out_dir, "hstop.json"), "w") as f:
        json.dump({"protocol": __doc__.split("usage:")[0].strip(), "angles": results, "models": models,
                   "flow_rule": {"beta": beta, "relative_rms": rms, "layers": rule}}, f, indent=1)
    lines = [f"| angle (deg) | H_stop (d) | stopped at | flowing at | logistic fit: H_50 [68%], width (d) | thicknesses (d): seeds stopped of {SEEDS} | wall s |",
             "|---|---|---|---|---|---|---|"]
    for r in results:
        if "h_stop" in r:
            h = f"{r['h_stop']:.2f} ± {r['h_stop_err']:.2f}"
            s, f_ = f"{r['stopped_at']:.2f}", f"{r['flowing_at']:.2f}"
        else:
            h = f"< {r['h_stop_below']}" if "h_stop_below" in r else f"> {r['h_stop_above']}"
            s = f_ = "-"
        tried = ", ".join(f"{x['H']:.2f}: {x['stopped_seeds']}" for x in sorted(r["runs"], key=lambda x: x["H"]))
        fit = r["logistic"]
        fit = f"{fit['h50']:.2f} [{fit['h50_lo']:.2f}, {fit['h50_hi']:.2f}], {fit['width']:.2f}" if fit else "-"
        lines.append(f"| {r['angle']:g} | {h} | {s} | {f_} | {fit} | {tried} | "
                     f"{sum(x['wall_seconds'] for x in r['runs']):.0f} |")
    lines += ["", "| angle (deg) | DEM | ngf-dynamic A = 0.8 | gradient nu = 0.64 | ngf-dynamic A = 0.62 | gradient nu = 0.384 |",
              "|---|---|---|---|---|---|"]
    for r in results:
        dem = f"{r['h_stop']:.2f} ± {r['h_stop_err']:.2f}" if "h_stop" in r else "-"
        cells = []
        for A, model in ((0.8, "ngf-dynamic"), (0.8, "gradient"), (0.62, "ngf-dynamic"), (0.62, "gradient")):
            m = [x for x in models if x["angle"] == r["angle"] and x["model"] == model and x["A"] == A][0]
            cells.append(f"{m['h_stop']:.2f}" if m["h_stop"] else "-")
        lines.append(f"| {r['angle']:g} | {dem} | " + " | ".join(cells) + " |")
    lines += ["", f"Flow rule over the {len(steady_rule)} steady layers of {len(rule)}: beta = {beta:.3f} "
              f"(u / sqrt(g H) = beta H / H_stop), relative RMS {rms:.2f}", "",
              f"| angle | H / H_stop | H | u (sqrt(g d)), last {RULE_WINDOW:g} | the {RULE_WINDOW:g} before | steady | u / sqrt(g H) |",
              "|---|---|---|---|---|---|---|"]
    for r in rule:
        lines.append(f"| {r['angle']:g} | {r['H_over_H_stop']:g} | {r['H']:.1f} | {r['u']:.3f} | {r['u_previous_window']:.3f} | "
                     f"{'yes' if r['steady'] else 'no'} | {r['froude']:.3f} |")
    with open(os.path.join(out_dir, "hstop.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    # Pass: H_stop bracketed at every angle and falling with the angle; the flow rule within 15%
    # (RMS, relative) over at least two thirds of the layers, steady.
    found = [r["h_stop"] for r in results if "h_stop" in r]
    ok = len(found) == len(results) and all(a > b for a, b in zip(found, found[1:]))
    ok &= len(steady_rule) >= 2 * len(rule) / 3 and rms < 0.15
    print("validation", "passed" if ok else "FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""The creep checks of the walled validation flows (walled_flows.sh), on one run file.

Usage: walled_check.py RUN.h5 OUT.dat   (prints per strip I, D, caging, D/(d^2 shear rate), writes
the strips to OUT.dat for the figure, exits 1 if a check fails). creep_check() is the check itself,
on arrays, so that test_walled_check.py can give it profiles whose verdict is known.

The checks (strips within 2 d of a wall left out; yield mu_s from the scene's [model]):
- every strip whose shear rate exceeds twice its error shears with the stress: the sign of the
  shear rate opposite to that of sigma_xy (compression positive);
- I falls away from the driving wall(s) (PSG: towards the bottom, from 3 d below the moving wall;
  PF: from each wall towards the centre, where sigma_xy changes sign): no strip's I rises beyond
  twice the error of the difference above the nearest resolved strip (I / err >= 3) before it in
  the walk. Between two strips that are both unresolved nothing is compared: where I is within
  errors of zero (the PF plug's centre) the order of two values is the order of two noises;
- the creep below yield in decades: from I where mu crosses mu_s down to the smallest resolved I
  (at least 1 decade).
"""
import re
import sys

import numpy as np

RESOLVED = 3.0  # I / err from which a strip's creep counts as measured
RISE = 2.0      # a rise beyond this many errors of the difference fails


def walks_of(y, sxy, H, poiseuille):
    """Strips in the order of each walk away from a driving wall (indices into y)."""
    inner = [k for k in range(len(y)) if 2.0 < y[k] < H - 2.0]
    if not poiseuille:
        # PSG: from 3 d below the moving wall (within 3 d of the rough moving wall I falls towards
        # it while mu rises: the wall layer, seen with the grain-weighted estimator as well; not
        # the creep)
        return inner, [[k for k in inner if y[k] < H - 3.0][::-1]]
    centre = min(inner, key=lambda k: abs(sxy[k]))
    return inner, [[k for k in inner if k <= centre], [k for k in inner if k >= centre][::-1]]


def creep_check(y, mu, I, Ie, g, ge, sxy, mu_s, poiseuille, H=None):
    """Returns (ok, report lines) for one flow's profiles."""
    y, mu, I, Ie, g, ge, sxy = (np.asarray(a, dtype=float) for a in (y, mu, I, Ie, g, ge, sxy))
    if H is None:
        H = y[-1] + 0.5 * (y[1] - y[0])
    inner, walks = walks_of(y, sxy, H, poiseuille)
    report = []
    against = [k for k in inner if abs(g[k]) > 2 * ge[k] and np.sign(g[k]) == np.sign(sxy[k])]
    report.append(f"strips shearing against the stress (|rate| > 2 err, same sign as sigma_xy): {len(against)}"
                  + (" at y = " + ", ".join(f"{y[k]:.1f}" for k in against) if against else ""))

    def resolved(k):
        return Ie[k] > 0 and I[k] / Ie[k] >= RESOLVED

    rises = []
    for walk in walks:
        ref = None  # the nearest resolved strip so far
        for k in walk:
            if ref is not None and I[k] - I[ref] > RISE * np.hypot(Ie[ref], Ie[k]):
                rises.append((y[ref], y[k], I[ref], I[k]))
            if resolved(k):
                ref = k
    report.append(f"rises of I away from the driving wall(s) beyond {RISE:g} errors: {len(rises)}"
                  + "".join(f"\n  y {ya:.1f} -> {yb:.1f}: {Ia:.3g} -> {Ib:.3g}" for ya, yb, Ia, Ib in rises))
    sub = [k for k in inner if mu[k] < mu_s]
    signif = [k for k in sub if resolved(k)]
    decades = 0.0
    if sub and signif:
        # I where mu crosses mu_s: log-interpolated between the strips on either side of the crossing
        cross = None
        walk = walks[0]
        for a, b in zip(walk, walk[1:]):
            if mu[a] >= mu_s > mu[b] and I[a] > 0 and I[b] > 0:
                w = (mu[a] - mu_s) / (mu[a] - mu[b])
                cross = float(np.exp((1 - w) * np.log(I[a]) + w * np.log(I[b])))
                break
        floor = min(I[k] for k in signif)
        if cross:
            decades = float(np.log10(cross / floor))
            report.append(f"below yield (mu < {mu_s}): {len(sub)} strips, {len(signif)} with I/err >= {RESOLVED:g}; "
                          f"I at yield {cross:.3g}, smallest significant I {floor:.3g}: {decades:.2f} decades of creep")
        else:
            report.append(f"below yield (mu < {mu_s}): {len(sub)} strips, {len(signif)} with I/err >= {RESOLVED:g}; "
                          "mu does not cross mu_s along the walk")
    else:
        report.append(f"below yield (mu < {mu_s}): no strip with a significant I")
    ok = not against and not rises and decades >= 1
    return ok, report


def main(path, dat):
    import h5py
    with h5py.File(path, "r") as f:
        p = f["profiles"]
        y, mu, I, Ie = p["y"][:], p["mu"][:], p["inertial_number"][:], p["inertial_number_err"][:]
        D, De, g, ge = p["diffusivity"][:], p["diffusivity_err"][:], p["shear_rate"][:], p["shear_rate_err"][:]
        caged, amin, sxy = p["caged"][:], p["alpha_min"][:], p["sigma_xy"][:]
        run = dict(f["run"].attrs)
        scene = f.attrs["scene"]
        scene = scene.decode() if isinstance(scene, bytes) else scene
        geometry = f.attrs["geometry"]
        geometry = geometry.decode() if isinstance(geometry, bytes) else geometry
    print(f"{path}: {run['grains']} grains, {run['simulated_time']:.0f} t_i in {run['wall_seconds']:.0f} s "
          f"on {run['threads']} thread(s), {run['particle_steps_per_second']:.3g} particle-steps/s")
    print(f"{'y':>5} {'mu':>7} {'I':>9} {'I_err':>8} {'D':>9} {'D_err':>8} {'D/(d2 g)':>9} {'caged':>5} {'a_min':>6}")
    with open(dat, "w") as out:
        out.write("# y mu I I_err D D_err\n")
        for k in range(len(y)):
            ratio = D[k] / abs(g[k]) if g[k] != 0 and np.isfinite(D[k]) else float("nan")
            print(f"{y[k]:5.1f} {mu[k]:7.4f} {I[k]:9.3g} {Ie[k]:8.2g} {D[k]:9.3g} {De[k]:8.2g} {ratio:9.3f} "
                  f"{int(caged[k]):5d} {amin[k]:6.2f}")
            out.write(f"{y[k]} {mu[k]} {I[k]} {Ie[k]} {D[k]} {De[k]}\n")
    m = re.search(r"^mu_s\s*=\s*([0-9.eE+-]+)", scene, re.M)
    mu_s = float(m.group(1)) if m else 0.26
    ok, report = creep_check(y, mu, I, Ie, g, ge, sxy, mu_s, geometry == "poiseuille")
    print("\n".join(report))
    print("ok" if ok else "FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))

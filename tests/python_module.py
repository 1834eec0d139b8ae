#!/usr/bin/python3
"""The Python module against the command line: nlgran.predict on a stress profile equals
`nlgran predict SCENE --stress FILE` (every model, to 1e-12 of the largest value); read_run and
read_prediction return the files' arrays exactly; bad input raises ValueError naming the problem.
Usage: python_module.py BUILD_DIR NLGRAN GOLDEN_RUN"""
import os, subprocess, sys, tempfile
import numpy as np
import h5py

build, exe, golden = sys.argv[1], sys.argv[2], sys.argv[3]
sys.path.insert(0, os.path.join(build, "python"))
import nlgran

bad = []
work = tempfile.mkdtemp()
# a PSG-like profile: uniform shear stress, sigma_yy growing downwards (gravity)
y = np.linspace(0.0, 20.0, 41)
syy = 1 + 0.8 * 0.019 * (20 - y)
mu = -0.3 / syy  # signed: sigma_xy = -0.3
with open(os.path.join(work, "s.csv"), "w") as f:
    f.write("y,mu,pressure\n")
    for a, b, c in zip(y, mu, syy):
        f.write("%r,%r,%r\n" % (a, b, c))
keys = dict(mu_s=0.26, b=1.1, A=0.8, nu=0.5, grid=300)
with open(os.path.join(work, "scene.toml"), "w") as f:
    f.write('geometry = "plane_shear_gravity"\n[model]\n')  # --stress: no box or drive needed
    for k, v in keys.items():
        f.write("%s = %r\n" % (k, v))
models = ["local", "ngf", "ngf-dynamic", "scaling", "gradient"]
subprocess.run([exe, "predict", os.path.join(work, "scene.toml"), "--stress", os.path.join(work, "s.csv"),
                "--models", ",".join(models), "-o", os.path.join(work, "p.h5"), "-q"], check=True)
pred = nlgran.read_prediction(os.path.join(work, "p.h5"))
with h5py.File(os.path.join(work, "p.h5"), "r") as f:
    for m in models:
        r = nlgran.predict(y, mu, syy, model=m, **keys)
        worst = 0.0
        for q in ("inertial_number", "shear_rate", "diffusivity", "vx") + (("fluidity",) if "fluidity" in r else ()):
            cli = f["models/%s/%s" % (m, q)][:]
            worst = max(worst, np.max(np.abs(r[q] - cli)) / max(np.max(np.abs(cli)), 1e-300))
            if not np.array_equal(pred["models"][m][q], cli):
                bad.append("read_prediction %s/%s differs from the file" % (m, q))
        print("%-4s %-12s module against the command line: largest relative difference %.2g"
              % ("ok" if worst <= 1e-12 else "FAIL", m, worst))
        if worst > 1e-12:
            bad.append("%s differs by %.2g" % (m, worst))
    # the module's units are the files' own (the dataset attribute `units`), for every dataset
    for m in models:
        for q, u in pred["models"][m]["units"].items():
            if u != f["models/%s/%s" % (m, q)].attrs["units"]:
                bad.append("units of %s/%s: %r against the file's %r" % (m, q, u, f["models/%s/%s" % (m, q)].attrs["units"]))
    if pred["models"]["ngf"]["units"]["diffusivity"] != "d^2/t_i":
        bad.append("units of diffusivity: %r" % pred["models"]["ngf"]["units"]["diffusivity"])
# read_run: every profile and the MSD exactly as h5py reads them
run = nlgran.read_run(golden)
with h5py.File(golden, "r") as f:
    n = 0
    for k in f["profiles"]:
        if not np.array_equal(run["profiles"][k], f["profiles"][k][:], equal_nan=True):
            bad.append("read_run profiles/%s" % k)
        n += 1
    if not np.array_equal(run["msd"]["value"], f["msd/value"][:], equal_nan=True):
        bad.append("read_run msd/value")
        if run["profiles"]["units"][k] != f["profiles"][k].attrs["units"]:
            bad.append("read_run units of profiles/%s" % k)
    if run["profiles"]["units"]["shear_rate"] != "1/t_i" or run["geometry"] != f.attrs["geometry"]:
        bad.append("read_run units or geometry")
    print("ok   read_run: %d profile datasets and the MSD equal h5py's" % n)
# bad input
for args, kw, word in (((y, mu, -syy), {}, "pressure"), ((y[::-1], mu, syy), {}, "increasing"),
                       ((y, mu, syy), {"model": "nope"}, "nope"), ((y, mu, syy), {"mu_s": -1.0}, "mu_s"),
                       ((y, mu, syy), {"no_such_key": 1.0}, "no_such_key")):
    try:
        nlgran.predict(*args, **kw)
        bad.append("no error for %s" % word)
    except ValueError as e:
        if word not in str(e):
            bad.append("error for %s does not name it: %s" % (word, e))
        else:
            print("ok   ValueError: %s" % e)
try:
    nlgran.read_run(os.path.join(work, "s.csv"))
    bad.append("read_run of a CSV file")
except ValueError as e:
    print("ok   ValueError: %s" % e)
for b in bad:
    print("FAIL", b)
sys.exit(1 if bad else 0)

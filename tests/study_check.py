#!/usr/bin/python3
"""Checks the output of `nlgran study SET -o OUT`: every claim of the study is there with a verdict
and a finite value (or says why it could not be measured), every figure exists as PNG and PDF with
its script and data, every scene of SET has a run, and every flow that is not plane shear has its
report.  Usage: study_check.py OUT SET"""
import glob, json, math, os, sys

out, scene_dir = sys.argv[1], sys.argv[2]
CLAIMS = ["local_law_mu_s", "local_law_b", "creep_below_yield", "caging_below_yield", "no_caging_above_yield",
          "mu_0_from_caging", "diffusion_onset_strain", "msd_at_onset", "D_over_d2_shear_rate",
          "D_over_d2_shear_rate_below", "D_over_dv_d_above", "D_over_dv_d_breaks_below", "dv_below_yield",
          "collapse_exponent_mu", "collapse_exponent_y", "collapse_A_s", "collapse_B_s",
          "prediction_I_below_yield", "prediction_D_below_yield"]
FIGURES = ["fig1b_mu_I", "fig1df_I_y", "fig2a_msd_ps", "fig2bc_msd_walled", "fig2d_msd_strain", "fig3a_D_dv",
           "fig3b_dv_I", "fig3c_D_shear", "fig4a_mu_I", "fig4b_y0_I", "fig4c_collapse", "fig5_predictions",
           "fluidity_dv", "ngf_fluidity_residual"]
VERDICTS = {"reproduced", "partly", "not reproduced", "not measured"}
bad = []
study = json.load(open(os.path.join(out, "study.json")))
if study.get("format") != "nlgran-study-1":
    bad.append("format %r" % study.get("format"))
claims = {c["id"]: c for c in study["claims"]}
for cid in CLAIMS:
    c = claims.get(cid)
    if c is None:
        bad.append("claim %s missing" % cid)
        continue
    if c["verdict"] not in VERDICTS:
        bad.append("claim %s: verdict %r" % (cid, c["verdict"]))
    if not c["paper"] or not c["note"] or "tolerance" not in c["note"]:
        bad.append("claim %s: no statement or no tolerance in the note" % cid)
    finite = isinstance(c["ours"], (int, float)) and math.isfinite(c["ours"])
    if not finite and c["verdict"] != "not measured":
        bad.append("claim %s: ours = %r with verdict %s" % (cid, c["ours"], c["verdict"]))
    if finite and c["verdict"] == "not measured" and "constrain" not in c["note"]:
        bad.append("claim %s: a value but 'not measured' without saying why" % cid)
for extra in set(claims) - set(CLAIMS):
    bad.append("claim %s is not in the checker's list" % extra)
names = {f["name"]: f for f in study["figures"]}
for name in FIGURES:
    if name not in names:
        bad.append("figure %s missing from study.json" % name)
        continue
    for ext, magic in ((".png", b"\x89PNG"), (".pdf", b"%PDF"), (".gp", b"#")):
        path = os.path.join(out, "figures", name + ext)
        if not os.path.isfile(path) or os.path.getsize(path) < 100:
            bad.append("%s missing or empty" % path)
            continue
        if open(path, "rb").read(4)[:len(magic)] != magic:
            bad.append("%s is not a %s file" % (path, ext))
    data = [f for f in glob.glob(os.path.join(out, "figures", name + "*.dat"))]
    if not data:
        bad.append("figure %s has no data file" % name)
scenes = sorted(os.path.basename(p)[:-5] for p in glob.glob(os.path.join(scene_dir, "*.toml")))
runs = {os.path.basename(r["scene"])[:-5]: r for r in study["runs"]}
for s in scenes:
    r = runs.get(s)
    if r is None:
        bad.append("scene %s has no run in study.json" % s)
        continue
    if not (r["wall_seconds"] > 0 and r["grains"] > 0 and r["simulated_time"] > 0):
        bad.append("run %s: wall_seconds/grains/simulated_time not positive" % s)
    if r["geometry"] != "plane_shear" and not os.path.isfile(os.path.join(out, "reports", s, "report.md")):
        bad.append("run %s: no report" % s)
md = open(os.path.join(out, "study.md")).read()
for cid in CLAIMS:
    if "`%s`" % cid not in md:
        bad.append("study.md lacks claim %s" % cid)
for b in bad:
    print("FAIL", b)
verdicts = {}
for c in study["claims"]:
    verdicts[c["verdict"]] = verdicts.get(c["verdict"], 0) + 1
print("%d claims (%s), %d figures, %d runs checked" % (len(claims), ", ".join("%d %s" % (n, v) for v, n in sorted(verdicts.items())),
      len(names), len(runs)))
sys.exit(1 if bad else 0)

#!/usr/bin/env bash
# The files describe themselves: every dataset of the quick runs (PS, PSG, PF) and of predictions
# (every model, a transient, the convergence table) has non-empty `units` and `description`
# attributes that come from the table (not "unknown"); profiles, MSD, series and model profiles
# are tied to their coordinates by dimension scales; strings are UTF-8 (h5py gives str); counts and
# flags are integers; the root has the provenance (version, commit, command, date, threads, units).
# A version-1 run file (nlgran 0.1) is still read: predict from it equals predict from the
# version-2 file of the same run (tests/data/run-v2-ps.h5: the golden PS before the packing of 0.2.1
# changed the runs).
set -u
nlgran=$1 golden=$2 scenes=$3 v1=$4 v2=$5
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
psg=$scenes/quick/psg-H20.toml ps=$scenes/quick/ps-H20-I0.05.toml
"$nlgran" predict "$psg" --from "$golden/psg-H20.h5" -o "$work/p.h5" -q --transient 20 --convergence --models local,ngf,ngf-dynamic,scaling,gradient ||
  { echo "FAIL predict"; exit 1; }
"$nlgran" predict "$ps" --from "$v2" -o "$work/ps2.h5" -q --models local,scaling || exit 1
"$nlgran" predict "$ps" --from "$v1" -o "$work/ps1.h5" -q --models local,scaling ||
  { echo "FAIL predict from a version-1 run file"; exit 1; }
/usr/bin/python3 - "$work" "$golden" <<'PY'
import sys, glob, h5py, numpy as np
work, golden = sys.argv[1], sys.argv[2]
bad, datasets = [], 0
def check_file(path, kind):
    global datasets
    with h5py.File(path, "r") as f:
        for key in ("format", "units", "version", "commit", "command", "date", "scene", "geometry"):
            if not isinstance(f.attrs.get(key), str) or not f.attrs[key]:
                bad.append(f"{path}: root attribute {key} missing or not a UTF-8 string")
        if not isinstance(f.attrs.get("threads"), np.integer):
            bad.append(f"{path}: root attribute threads missing or not an integer")
        def visit(name, obj):
            global datasets
            if not isinstance(obj, h5py.Dataset):
                return
            datasets += 1
            u, d = obj.attrs.get("units"), obj.attrs.get("description")
            if not isinstance(u, str) or not u or u == "unknown":
                bad.append(f"{path}:/{name}: units {u!r}")
            if not isinstance(d, str) or len(d) < 8 or "undocumented" in d:
                bad.append(f"{path}:/{name}: description {d!r}")
            leaf = name.split("/")[-1]
            if (leaf.endswith("_count") or leaf in ("count", "bulk_count", "diffusive", "caged", "grid")) \
                    and obj.dtype.kind != "i":
                bad.append(f"{path}:/{name}: a count or flag stored as {obj.dtype}")
            if leaf.endswith(("diffusive_err", "caged_err", "diffusive_count", "caged_count")):
                bad.append(f"{path}:/{name}: a flag with an error bar or count")
            scale = {"profiles": "/profiles/y", "series": "/series/t"}.get(name.split("/")[0])
            if kind == "prediction" and name.startswith("models/") and name.count("/") == 2 and leaf != "y":
                scale = "/" + name.rsplit("/", 1)[0] + "/y"
            if scale and leaf not in ("y", "t") and obj.ndim == 1:
                got = [s.name for s in obj.dims[0].values()]
                if got != [scale]:
                    bad.append(f"{path}:/{name}: dimension 0 scale {got}, expected {scale}")
        f.visititems(visit)
        if kind == "run":
            dims = [[s.name for s in d.values()] for d in f["msd/value"].dims]
            if dims != [["/profiles/y"], ["/msd/t"]]:
                bad.append(f"{path}: /msd/value dimension scales {dims}")
            if "series/mu" in f or "series/mu_contact" not in f and f.attrs["geometry"] == "plane_shear":
                bad.append(f"{path}: series/mu (the contact stress ratio) is series/mu_contact in version 2")
        else:
            if not f.attrs["run"].startswith("/"):
                bad.append(f"{path}: attribute run {f.attrs['run']!r} is not an absolute path")
            for m in f["models"]:
                for k, v in f["models"][m].attrs.items():
                    if k in ("stat_steps", "stat_newton_iterations", "stat_residual_evaluations") \
                            and not isinstance(v, np.integer):
                        bad.append(f"{path}: /models/{m} attribute {k} is {type(v).__name__}")
            if path.endswith("/p.h5") and ("transient" not in f["models/ngf-dynamic"] or "convergence" not in f):
                bad.append(f"{path}: no transient or convergence table to check")
for p in sorted(glob.glob(golden + "/*.h5")):
    check_file(p, "run")
for p in ("p.h5", "ps2.h5"):
    check_file(work + "/" + p, "prediction")
# version 1 read as version 2: the same predictions
with h5py.File(work + "/ps1.h5", "r") as a, h5py.File(work + "/ps2.h5", "r") as b:
    for m in b["models"]:
        for q in b["models"][m]:
            if not np.array_equal(a["models"][m][q][()], b["models"][m][q][()], equal_nan=True):
                bad.append(f"predict from the version-1 file: /models/{m}/{q} differs")
for b_ in bad:
    print("FAIL", b_)
print(f"{datasets} datasets of 3 run files and 2 prediction files checked; {len(bad)} problems")
sys.exit(1 if bad else 0)
PY

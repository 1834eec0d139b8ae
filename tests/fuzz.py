#!/usr/bin/python3
"""Seeded, deterministic mutation fuzzing of nlgran's inputs (the default suite).

Three families of damaged input, each fed to the program it belongs to:
  scenes       mutants of the shipped quick scenes (durations cut so that a valid one runs in
               about a second) -> `nlgran run`
  run files    a small run file truncated, with bytes flipped (refused by the file's checksum),
               datasets removed, reshaped or retyped, attributes removed (the checksum then
               recorded: left to the reader's checks) -> `nlgran predict --from`, `nlgran fit-local`
  checkpoints  a real checkpoint truncated or with bits flipped (refused by its CRC-32), and
               with bytes changed and the CRC recomputed (refused by the state checks, or run)
               -> `nlgran run --resume`
Every case must end in exit 0 with a valid output, exit 2 with one line on stderr and no output
file, or exit 3 (a simulation that cannot go on); never a crash, never exit 1. A run that is
still going after its time limit gets SIGINT and must stop with exit 130 within 2 s (or, if it
was finishing, exit 0 with a valid output). A damaged
checkpoint (bits flipped, CRC not fixed) must never give exit 0 with a result that differs from
the unbroken run's.

usage: fuzz.py NLGRAN SCENES_QUICK_DIR [--seed S] [--scenes N] [--runs N] [--checkpoints N]
"""
import argparse
import collections
import concurrent.futures
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import zlib

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import h5seal  # noqa: E402

TIME_LIMIT = 6.0  # s per case before SIGINT

ap = argparse.ArgumentParser()
ap.add_argument("nlgran")
ap.add_argument("quick")
ap.add_argument("--seed", type=int, default=20261213)
ap.add_argument("--scenes", type=int, default=520)
ap.add_argument("--runs", type=int, default=80)
ap.add_argument("--checkpoints", type=int, default=40)
args = ap.parse_args()
rng = random.Random(args.seed)  # the checkpoint cases (run one after the other)


def case_rng(family, k):
    """The generator of one case of a family run by the worker threads: its own, seeded by the
    seed, the family and the case number, so that a failure's case number reproduces it whatever
    order the threads ran the cases in."""
    return random.Random(f"{args.seed}/{family}/{k}")
work = tempfile.mkdtemp(prefix="nlgran-fuzz-")
outcomes = collections.Counter()
failures = []


def run(argv, expect_output=None, limit=TIME_LIMIT):
    """Runs nlgran; returns (outcome, rc, stderr). outcome: ok, refused, stopped, interrupted, or a
    failure: crash, exit1, noisy (exit 2 with more or fewer than one line), leftover, hang."""
    p = subprocess.Popen([args.nlgran] + argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                         env=dict(os.environ, OMP_NUM_THREADS="1"))
    try:
        _, err = p.communicate(timeout=limit)
        interrupted = False
    except subprocess.TimeoutExpired:
        p.send_signal(signal.SIGINT)
        interrupted = True
        try:
            _, err = p.communicate(timeout=2.0)
        except subprocess.TimeoutExpired:
            p.kill()
            p.communicate()
            return "hang", None, "no exit within 2 s of SIGINT"
    err = err.decode(errors="replace")
    rc = p.returncode
    lines = [l for l in err.splitlines() if not l.startswith("nlgran: warning:")]
    if rc < 0:
        return "crash", rc, err
    if interrupted:
        # exit 0 after SIGINT: the run ended its last steps within the grace period and wrote its
        # result (nlgran does not throw away a finished simulation); the callers check that output
        # as for any "ok". Seen once in CI: a scene mutant that ran ~6 s, the limit.
        return ("interrupted" if rc == 130 else "ok" if rc == 0 else "exit%d" % rc), rc, err
    if rc == 0:
        return "ok", rc, err
    if rc == 2:
        if len(lines) != 1:
            return "noisy", rc, err
        if expect_output and os.path.exists(expect_output):
            return "leftover", rc, err
        return "refused", rc, err
    if rc == 3:
        return "stopped", rc, err
    return "exit%d" % rc, rc, err


def record(family, outcome, what, err):
    outcomes[(family, outcome)] += 1
    if outcome not in ("ok", "refused", "stopped", "interrupted"):
        failures.append(f"{family}: {outcome}: {what}: {err.strip()[:300]}")


def valid_run_file(path):
    try:
        with h5py.File(path, "r") as f:
            y = f["profiles/y"][()]
            return len(y) > 0 and all(f["profiles"][k].shape[0] == len(y) for k in f["profiles"])
    except Exception:
        return False


# ---------------------------------------------------------------- scenes
def cut(text):
    """A quick scene made short: a valid mutant runs in about a second."""
    text = re.sub(r"(?m)^warmup = .*$", "warmup = 1.0", text)
    text = re.sub(r"(?m)^duration = .*$", "duration = 2.0", text)
    text = re.sub(r"(?m)^height = .*$", "height = 12.0", text)
    text = re.sub(r"(?m)^length = .*$", "length = 12.0", text)
    return text


KEYS = ["seed", "name", "geometry", "grains.polydispersity", "grains.friction", "grains.restitution",
        "grains.stiffness", "grains.tangential_ratio", "box.height", "box.length", "box.packing_fraction",
        "drive.inertial_number", "drive.wall_velocity", "drive.gravity", "run.warmup", "run.duration",
        "run.dt_fraction", "run.checkpoint_every", "measure.bin_width", "measure.msd_origins",
        "measure.msd_lags", "measure.trajectory_every", "measure.cage_events", "measure.cage_radius",
        "measure.caging_alpha", "model.mu_s", "model.b", "model.A", "model.t0", "model.wall_bc",
        "model.grid", "grains.fricton", "box.hieght", "drive.angle"]
VALUES = ["0", "-1", "1", "0.5", "0.84", "0.1", "1e-300", "1e300", "nan", "inf", "-inf", "1e8", "5", "1e5",
          "3", "true", "\"x\"", "\"plane_shear\"", "\"poiseuille\"", "[1, 2]", "{a = 1}", "9223372036854775807",
          "-9223372036854775808", "0.001", "2.5", "1000", "\"\"", "0x10", "1_000", "1979-05-27"]


def mutate_scene(text, rng):
    lines = text.splitlines()
    for _ in range(rng.choice([1, 1, 1, 2, 3])):
        op = rng.randrange(9)
        numeric = [i for i, l in enumerate(lines) if re.match(r"^\w+ = [-0-9.e+]+$", l)]
        if op == 0 and numeric:  # scale a number
            i = rng.choice(numeric)
            k, v = lines[i].split(" = ")
            lines[i] = f"{k} = {float(v) * 10 ** rng.uniform(-4, 4):.6g}"
        elif op == 1 and numeric:  # a special value
            i = rng.choice(numeric)
            lines[i] = lines[i].split(" = ")[0] + " = " + rng.choice(VALUES)
        elif op == 2 and lines:  # delete a line
            del lines[rng.randrange(len(lines))]
        elif op == 3 and lines:  # duplicate a line
            i = rng.randrange(len(lines))
            lines.insert(i, lines[i])
        elif op == 4:  # add a key, maybe in the wrong table
            key = rng.choice(KEYS)
            table, _, name = key.rpartition(".")
            lines.append(f"[{table}]" if table else "")
            lines.append(f"{name} = {rng.choice(VALUES)}")
        elif op == 5:  # another geometry
            lines = [re.sub(r'^geometry = ".*"', 'geometry = "' + rng.choice(
                ["plane_shear", "plane_shear_gravity", "poiseuille", "inclined"]) + '"', l) for l in lines]
        elif op == 6 and lines:  # truncate
            text2 = "\n".join(lines)
            return text2[:rng.randrange(len(text2) + 1)]
        elif op == 7:  # flip a byte
            b = bytearray("\n".join(lines).encode())
            if b:
                b[rng.randrange(len(b))] ^= 1 << rng.randrange(8)
            return b.decode("latin-1")
        elif op == 8 and numeric:  # a number as a string or a bool
            i = rng.choice(numeric)
            k, v = lines[i].split(" = ")
            lines[i] = f"{k} = " + rng.choice([f'"{v}"', "true", f"[{v}]"])
    return "\n".join(lines) + "\n"


bases = {}
for name in sorted(os.listdir(args.quick)):
    if name.endswith(".toml"):
        with open(os.path.join(args.quick, name)) as f:
            bases[name] = cut(f.read())


def scene_case(k):
    base = sorted(bases)[k % len(bases)]
    text = mutate_scene(bases[base], case_rng("scene", k))
    d = os.path.join(work, f"s{k}")
    os.mkdir(d)
    scene = os.path.join(d, "scene.toml")
    with open(scene, "w", encoding="latin-1") as f:
        f.write(text)
    out = os.path.join(d, "run.h5")
    outcome, rc, err = run(["run", scene, "-o", out, "--quiet", "--threads", "1"], expect_output=out)
    if outcome == "ok" and not valid_run_file(out):
        outcome = "invalid"
    shutil.rmtree(d)
    return "scene", outcome, f"mutant {k} of {base}: {text!r}"[:400], err


# ---------------------------------------------------------------- run files and checkpoints
def make_reference():
    scene = os.path.join(work, "ps.toml")
    with open(scene, "w") as f:
        f.write(bases["ps-H20-I0.05.toml"].replace("duration = 2.0", "duration = 4.0"))
    ref = os.path.join(work, "ref.h5")
    outcome, _, err = run(["run", scene, "-o", ref, "--quiet", "--threads", "1"], limit=60)
    if outcome != "ok":
        sys.exit(f"FAIL reference run: {outcome}: {err}")
    return scene, ref


def mutate_run_file(ref, path, rng):
    shutil.copy(ref, path)
    op = rng.randrange(8)
    if op in (0, 1):  # bytes: truncate or flip
        size = os.path.getsize(path)
        with open(path, "r+b") as f:
            if op == 0:
                f.truncate(rng.randrange(size))
            else:
                for _ in range(rng.choice([1, 4, 32])):
                    pos = rng.randrange(size)
                    f.seek(pos)
                    b = f.read(1)
                    f.seek(pos)
                    f.write(bytes([b[0] ^ (1 << rng.randrange(8))]))
        return f"bytes op {op}"
    with h5py.File(path, "r+") as f:
        names = []
        f.visititems(lambda n, o: names.append(n) if isinstance(o, h5py.Dataset) else None)
        target = rng.choice(names)
        data = f[target][()]
        if op == 2:
            del f[target]
        elif op == 3 and np.ndim(data) >= 1 and len(data) > 1:
            del f[target]
            f[target] = data[: rng.randrange(len(data))]
        elif op == 4:
            del f[target]
            f[target] = np.concatenate([np.ravel(data), np.ravel(data)])
        elif op == 5:
            del f[target]
            f[target] = np.full(np.shape(data), rng.choice([np.nan, np.inf, -1.0, 1e300]))
        elif op == 6:
            del f[target]
            f[target] = "text"
        else:
            group = rng.choice(["", "run"])
            attrs = f[group].attrs if group else f.attrs
            keys = list(attrs)
            if keys:
                key = rng.choice(keys)
                if rng.random() < 0.5:
                    del attrs[key]
                else:
                    attrs[key] = rng.choice(["", "x", -1.0, 1e300])
    h5seal.reseal(path)  # a consistent file with wrong content: left to the reader's checks
    return f"h5 op {op} on {target}"


def run_file_case(k, scene, ref):
    d = os.path.join(work, f"r{k}")
    os.mkdir(d)
    path = os.path.join(d, "damaged.h5")
    what = mutate_run_file(ref, path, case_rng("run file", k))
    out = os.path.join(d, "p.h5")
    results = []
    outcome, rc, err = run(["predict", scene, "--from", path, "--models", "local,ngf", "-o", out, "--quiet"],
                           expect_output=out)
    results.append(("run file/predict", outcome, f"{what}", err))
    outcome, rc, err = run(["fit-local", path], expect_output=None)
    results.append(("run file/fit-local", outcome, f"{what}", err))
    shutil.rmtree(d)
    return results


def crc_fixed(data):
    body = data[:-4]
    return body + zlib.crc32(body).to_bytes(4, "little")


def checkpoint_cases(scene_text):
    scene = os.path.join(work, "ck.toml")
    with open(scene, "w") as f:
        f.write(scene_text)
    full = os.path.join(work, "ck-full.h5")
    outcome, _, err = run(["run", scene, "-o", full, "--quiet", "--threads", "1"], limit=120)
    if outcome != "ok":
        sys.exit(f"FAIL checkpoint reference run: {outcome}: {err}")
    stopped = os.path.join(work, "ck.h5")
    p = subprocess.Popen([args.nlgran, "run", scene, "-o", stopped, "--quiet", "--threads", "1"],
                         stderr=subprocess.DEVNULL)
    # the last checkpoint the run writes before it ends (and deletes it): written by rename, so a
    # file that opens is whole. (A fixed 0.3 s sleep after the first checkpoint, then SIGINT, raced
    # the end of the run, 0.56 s on a fast core.)
    good = None
    while p.poll() is None:
        try:
            with open(stopped + ".checkpoint", "rb") as f:
                good = f.read()
        except FileNotFoundError:
            pass
        time.sleep(0.005)
    if p.returncode != 0 or good is None:
        sys.exit(f"FAIL checkpoint: the run (exit {p.returncode}) wrote no checkpoint before its end")
    with h5py.File(full, "r") as f:
        reference = {k: f["profiles"][k][()] for k in f["profiles"]}
    results = []
    for k in range(args.checkpoints):
        data = bytearray(good)
        kind = ["truncate", "flip", "flip", "forged"][k % 4]
        if kind == "truncate":
            data = data[: rng.randrange(len(data))]
        else:
            for _ in range(rng.choice([1, 1, 3])):
                # half of the flips in the first 4 kB: the header, counts, the neighbour list
                pos = rng.randrange(min(len(data) - 4, 4096) if rng.random() < 0.5 else len(data) - 4)
                data[pos] ^= 1 << rng.randrange(8)
            if kind == "forged":
                data = bytearray(crc_fixed(bytes(data)))
        d = os.path.join(work, f"c{k}")
        os.mkdir(d)
        out = os.path.join(d, "ck.h5")
        with open(out + ".checkpoint", "wb") as f:
            f.write(data)
        outcome, rc, err = run(["run", scene, "-o", out, "--quiet", "--resume"], expect_output=out, limit=30)
        if outcome == "ok":
            if not valid_run_file(out):
                outcome = "invalid"
            elif kind != "forged":
                with h5py.File(out, "r") as f:
                    same = all(np.array_equal(f["profiles"][n][()], v, equal_nan=True) for n, v in reference.items())
                if not same:
                    outcome = "silently different"
        results.append((f"checkpoint/{kind}", outcome, f"case {k}", err))
        shutil.rmtree(d)
    return results


try:
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        for family, outcome, what, err in pool.map(scene_case, range(args.scenes)):
            record(family, outcome, what, err)
    scene, ref = make_reference()
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        for results in pool.map(lambda k: run_file_case(k, scene, ref), range(args.runs)):
            for r in results:
                record(*r)
    ck_scene = bases["ps-H20-I0.05.toml"].replace("duration = 2.0", "duration = 150.0") + \
        "\n[run]\ncheckpoint_every = 0.1\n" if "[run]" not in bases["ps-H20-I0.05.toml"] else \
        bases["ps-H20-I0.05.toml"].replace("duration = 2.0", "duration = 150.0\ncheckpoint_every = 0.1")
    for r in checkpoint_cases(ck_scene):
        record(*r)
finally:
    shutil.rmtree(work, ignore_errors=True)

families = sorted({f for f, _ in outcomes})
for family in families:
    counts = {o: n for (f, o), n in outcomes.items() if f == family}
    print(f"{family:22s} " + "  ".join(f"{o} {n}" for o, n in sorted(counts.items())))
for line in failures[:20]:
    print("FAIL", line)
print(f"{sum(outcomes.values())} cases, {len(failures)} failures (seed {args.seed})")
sys.exit(1 if failures else 0)

#!/usr/bin/python3
"""Are two run files the same simulation? Every dataset bitwise equal (values, shape, type) and
every attribute equal, except what describes the process rather than the physics: wall time and
speed (/run wall_seconds, particle_steps_per_second) and the program version (/version and the
provenance attributes: commit, command, date). Prints one line per difference; exit 1 if any.

usage: run_files_identical.py A.h5 B.h5
"""
import sys

import h5py
import numpy as np

PROCESS = {("run", "wall_seconds"), ("run", "particle_steps_per_second"), ("", "version"), ("", "commit"),
           ("", "command"), ("", "date"), ("", "threads_used")}


def items(f):
    out = {}
    f.visititems(lambda name, obj: out.__setitem__(name, obj))
    return out


def scales(dataset):
    return [[s.name for s in dim.values()] for dim in dataset.dims]


def same(a, b):
    a, b = np.asarray(a), np.asarray(b)
    if a.shape != b.shape or a.dtype != b.dtype:
        return False
    if a.dtype.kind == "f":
        return a.tobytes() == b.tobytes()
    return bool(np.all(a == b))


def main():
    if len(sys.argv) != 3:
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    diffs = []
    with h5py.File(sys.argv[1], "r") as fa, h5py.File(sys.argv[2], "r") as fb:
        ia, ib = items(fa), items(fb)
        for name in sorted(set(ia) ^ set(ib)):
            diffs.append(f"{name}: only in {'the first' if name in ia else 'the second'} file")
        for name, obj in [("", fa)] + sorted(ia.items()):
            other = fb if name == "" else ib.get(name)
            if other is None:
                continue
            if isinstance(obj, h5py.Dataset) and not same(obj[()], other[()]):
                diffs.append(f"{name}: values differ")
            if isinstance(obj, h5py.Dataset) and scales(obj) != scales(other):
                diffs.append(f"{name}: dimension scales {scales(obj)} != {scales(other)}")
            # the scales' references point into their own file: compared by name above
            keys = (set(obj.attrs) | set(other.attrs)) - {"DIMENSION_LIST", "REFERENCE_LIST"}
            for key in sorted(keys):
                if (name, key) in PROCESS:
                    continue
                if key not in obj.attrs or key not in other.attrs:
                    diffs.append(f"{name or '/'} attribute {key}: only in one file")
                elif not same(obj.attrs[key], other.attrs[key]):
                    diffs.append(f"{name or '/'} attribute {key}: {obj.attrs[key]!r} != {other.attrs[key]!r}")
    for d in diffs:
        print(d)
    print(f"{len(diffs)} differences between {sys.argv[1]} and {sys.argv[2]}")
    return 1 if diffs else 0


if __name__ == "__main__":
    sys.exit(main())

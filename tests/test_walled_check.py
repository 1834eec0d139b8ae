#!/usr/bin/python3
"""The walled validation's creep check (tests/validation/walled_check.py) on profiles whose verdict
is known: a creeping PF and PSG profile pass; a resolved rise, a resolved bump beyond an unresolved
strip, a strip shearing against the stress and less than a decade of creep each fail; the order of
two unresolved strips at the PF centre decides nothing."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "validation"))
from walled_check import creep_check  # noqa: E402

MU_S = 0.2641
failures = []


def pf_profile():
    """PF of 43 strips: sigma_xy linear through 0 at y = 21.7, mu = |sigma_xy| (P = 1), I of the
    local law above yield, falling by a decade every 3 d below it and linearly to 0 at the centre;
    errors 10% + 1e-5 (so that the strips next to the centre are unresolved)."""
    y = np.arange(43) + 0.5
    yc = 21.7
    sxy = 0.0302 * (y - yc)
    mu = np.abs(sxy)
    dist = np.abs(y - yc)
    below = 8.75 - dist  # distance below yield
    I = np.where(below < 0, 0.03 * (1 - below), 0.03 * 10 ** (-below / 3)) * np.minimum(dist, 1.0)
    Ie = 0.1 * I + 1e-5
    g = -np.sign(sxy) * I
    return dict(y=y, mu=mu, I=I, Ie=Ie, g=g, ge=Ie.copy(), sxy=sxy)


def psg_profile():
    """PSG of 30 strips, moving wall on top: mu and I fall towards the bottom wall."""
    y = np.arange(30) + 0.5
    sxy = -0.5 * np.ones_like(y)  # sign only; mu carries the magnitude
    mu = 0.20 + 0.15 * y / 30
    I = 1e-4 * 10 ** (4.0 * y / 30)
    Ie = 0.1 * I
    return dict(y=y, mu=mu, I=I, Ie=Ie, g=-np.sign(sxy) * I, ge=Ie.copy(), sxy=sxy)


def expect(name, p, poiseuille, want):
    ok, report = creep_check(p["y"], p["mu"], p["I"], p["Ie"], p["g"], p["ge"], p["sxy"], MU_S, poiseuille)
    status = "as expected" if ok == want else "WRONG"
    print(f"{name}: {'passes' if ok else 'fails'} ({status})")
    if ok != want:
        print("  " + "\n  ".join(report))
        failures.append(name)


def strip(p, yv):
    return int(np.argmin(np.abs(p["y"] - yv)))


def set_creep(p, k, I, err=None):
    """Strip k creeps at I (with the stress: the sign of g opposite to that of sigma_xy)."""
    p["I"][k], p["g"][k] = I, -np.sign(p["sxy"][k]) * I
    if err is not None:
        p["Ie"][k] = p["ge"][k] = err


def rise(p, y_from, y_to, errors):
    """The strip at y_to creeps `errors` errors of the difference above the strip at y_from."""
    a, b = strip(p, y_from), strip(p, y_to)
    set_creep(p, b, p["I"][a] + errors * np.hypot(p["Ie"][a], p["Ie"][b]))


# 1. the creeping profiles pass
expect("PF creep", pf_profile(), True, True)
expect("PSG creep", psg_profile(), False, True)

# 2. the two centre strips unresolved, the one nearer the stress zero higher by just over 2
#    errors (as a plug whose velocity maximum is off the stress zero makes it): nothing is compared
#    between two unresolved strips
p = pf_profile()
a, b = strip(p, 22.5), strip(p, 21.5)
set_creep(p, a, 0.0, 1.0e-5)
set_creep(p, b, 2.9e-5, 1.0e-5)  # I/err = 2.9: unresolved
assert p["I"][b] - p["I"][a] > 2 * np.hypot(p["Ie"][a], p["Ie"][b])  # a rise of 2.05 errors
expect("PF unresolved centre pair out of order", p, True, True)

# 3. a resolved rise of 3 errors between two sub-yield strips
p = pf_profile()
rise(p, 15.5, 16.5, 3)
expect("PF resolved rise", p, True, False)

# 4. a resolved bump beyond an unresolved strip: y = 18.5 unresolved, y = 19.5 (the centre side of it)
#    at 3 errors above the last resolved strip before them (y = 17.5)
p = pf_profile()
set_creep(p, strip(p, 18.5), 1e-5, 1e-5)
p["Ie"][strip(p, 19.5)] = 0.1 * p["I"][strip(p, 17.5)]
rise(p, 17.5, 19.5, 3)
expect("PF resolved bump beyond an unresolved strip", p, True, False)

# 5. one strip shearing against the stress by 3 errors
p = pf_profile()
k = strip(p, 10.5)
p["g"][k] = -p["g"][k]
expect("PF strip shearing against the stress", p, True, False)

# 6. less than a decade of resolved creep below yield
p = pf_profile()
sub = p["mu"] < MU_S
p["Ie"][sub] = p["I"][sub]  # I/err = 1 everywhere below yield
p["Ie"][sub & (np.abs(p["y"] - 21.7) > 7.5)] *= 0.2  # resolved only just below yield
expect("PF less than a decade", p, True, False)

# 7. PSG: a resolved rise towards the bottom wall
p = psg_profile()
rise(p, 12.5, 11.5, 3)
expect("PSG resolved rise", p, False, False)

if failures:
    print(f"{len(failures)} case(s) judged wrongly: " + ", ".join(failures))
    sys.exit(1)
print("all cases judged as expected")

#!/usr/bin/python3
"""The inclined plane's logistic fit of H_stop (tests/validation/inclined_hstop.py,
logistic_h_stop) on stopping outcomes drawn from a known law P(stop | H) = 1/(1 + exp((H - H_50)/w)):
with many seeds it finds H_50 and w; with the validation's design (5 seeds at 7 thicknesses) its
68% interval covers the true H_50 in about 68% of draws; outcomes that all stop or all flow give
no fit."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "validation"))
from inclined_hstop import logistic_h_stop  # noqa: E402

H50, WIDTH = 8.0, 0.6
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def draw(rng, H, seeds):
    p = 1.0 / (1.0 + np.exp((np.asarray(H) - H50) / WIDTH))
    return rng.binomial(seeds, p)


rng = np.random.default_rng(12345)

# Many seeds: the fit recovers the law.
H = np.linspace(5.0, 11.0, 13)
fit = logistic_h_stop(H, draw(rng, H, 400), [400] * len(H))
check(abs(fit["h50"] - H50) < 0.05, f"H_50 from 400 seeds a thickness: {fit['h50']:.3f} (true {H50})")
check(abs(fit["width"] / WIDTH - 1) < 0.15, f"width: {fit['width']:.3f} (true {WIDTH})")
check(fit["h50_lo"] < H50 < fit["h50_hi"] and fit["h50_hi"] - fit["h50_lo"] < 0.1,
      f"68% interval [{fit['h50_lo']:.3f}, {fit['h50_hi']:.3f}] holds the truth and is narrow")

# The validation's design: 5 seeds at a bisection's thicknesses around H_50; the interval's coverage.
H = [5.0, 6.5, 7.25, 7.625, 8.0, 9.5, 11.0]
covered, draws = 0, 200
for _ in range(draws):
    fit = logistic_h_stop(H, draw(rng, H, 5), [5] * len(H))
    covered += fit is not None and fit["h50_lo"] <= H50 <= fit["h50_hi"]
check(0.58 <= covered / draws <= 0.80, f"68% interval covers H_50 in {covered} of {draws} draws of 5 seeds")

# No transition seen: no fit.
check(logistic_h_stop([2.0, 32.0], [5, 5], [5, 5]) is None, "every layer stops: no fit")
check(logistic_h_stop([2.0, 32.0], [0, 0], [5, 5]) is None, "every layer flows: no fit")

sys.exit(1 if failures else 0)

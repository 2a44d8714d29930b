#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 The Trajecta authors
"""The EDR Monte Carlo of recorder A of the 2018 IPTM crash test 3, vectorised in numpy.

A yardstick for tests/benchmarks/cli_vs_numpy.sh: the same chain as core/edr/montecarlo.cpp
(docs/edr-offaxis.md, "Uncertainty: Monte Carlo") on the same inputs as
tests/benchmarks/iptm2018-recorder-a.trajecta.json (the published Monte Carlo ranges), over
whole arrays: the delta-V at the CG, its direction (PDOF) and the closing speed of every
sample, then per output the extremes, the percentiles by the same rule (the order statistic
at round(p (n - 1)), by selection) and a 40-bin histogram. Its random numbers are numpy's,
not Trajecta's, so its figures agree with trajecta-cli's only statistically (medians within
a fraction of a per cent at 10^6 samples).

Usage: edr_numpy.py [SAMPLES] [SEED]    (needs numpy: apt-get install python3-numpy)
Prints one JSON object: per output best, min, max, p05, p50, p95 in SI units.
"""
import json
import math
import sys

import numpy as np

MPH, FT, INCH, LB, G = 0.44704, 0.3048, 0.0254, 0.45359237, 9.80665
DEG = math.pi / 180.0
MACINNIS = 0.1478  # k^2 = 0.1478 L WB, scatter 4.8 %


def draw(rng, n):
    """The sampled inputs (SI) of recorder A."""
    u = lambda lo, hi: rng.uniform(lo, hi, n)
    pm = lambda best, half: u(best - half, best + half)
    s = {}
    s["l"], s["t"] = 24.19 * MPH, 5.09 * MPH  # recorder axes, constant
    s["yaw"] = -90.0 * DEG
    s["rA"] = (pm(-7.80 * FT, 4 * INCH), pm(-1.50 * FT, 2 * INCH))
    s["m1"], s["m2"] = 2832 * LB, 3755 * LB  # kg (a weight of W lb is a mass of W lb)
    s["k1"] = MACINNIS * 190 * INCH * 107 * INCH * pm(1.0, 0.048)
    s["k2"] = MACINNIS * 200 * INCH * 112 * INCH * pm(1.0, 0.048)
    s["r1"] = (pm(-8.2 * FT, 4.6 * INCH), pm(1.46 * FT, 1 * INCH))
    s["r2"] = (u(72.56 * INCH, 84.56 * INCH), 1.3 * FT)
    s["theta"] = pm(-90.0 * DEG, 5.0 * DEG)
    s["e"] = u(0.05, 0.25)
    return s


def chain(s):
    """Delta-V at vehicle 1's CG, |dv|, and the closing speed, per sample (vehicle 1's own
    recorder: dv1 = dv)."""
    cy, sy = math.cos(s["yaw"]), math.sin(s["yaw"])
    ax, ay = cy * s["l"] - sy * s["t"], sy * s["l"] + cy * s["t"]
    rAx, rAy = s["rA"]
    rx, ry = s["r1"]
    ik2 = 1.0 / s["k1"]
    a, b = 1.0 + ry * rAy * ik2, -rx * rAy * ik2
    c, d = -ry * rAx * ik2, 1.0 + rx * rAx * ik2
    det = a * d - b * c
    ok = np.abs(det) >= 1e-9
    dvx, dvy = (d * ax - b * ay) / det, (-c * ax + a * ay) / det
    dv2 = dvx * dvx + dvy * dvy
    torque = rx * dvy - ry * dvx
    dw = torque * ik2
    ratio = s["m1"] / s["m2"]
    ct, st = np.cos(s["theta"]), np.sin(s["theta"])
    ox, oy = -ratio * dvx, -ratio * dvy
    fx, fy = ct * ox + st * oy, -st * ox + ct * oy
    r2x, r2y = s["r2"]
    torque2 = r2x * fy - r2y * fx
    dw2 = torque2 / s["k2"]
    inv_gamma = 1.0 + dw * torque / dv2
    inv_gamma2 = 1.0 + dw2 * torque2 / dv2 / (ratio * ratio)
    norm = np.sqrt(dv2)
    proj = np.abs(ct * dvx + st * dvy)
    ok &= (dv2 > 0.0) & (proj >= 1e-9 * norm)
    closing = norm * (inv_gamma + ratio * inv_gamma2) * norm / ((1.0 + s["e"]) * proj)
    return ok, dvx, dvy, norm, closing


def summary(x, best):
    n = x.size
    ranks = [int(math.floor(p * (n - 1) + 0.5)) for p in (0.05, 0.5, 0.95)]
    part = np.partition(x, ranks)
    np.histogram(x, bins=40, range=(x.min(), x.max()))
    return {"best": best, "min": float(x.min()), "max": float(x.max()),
            "p05": float(part[ranks[0]]), "p50": float(part[ranks[1]]),
            "p95": float(part[ranks[2]])}


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 1000000
    seed = int(sys.argv[2]) if len(sys.argv) > 2 else 2018
    s = draw(np.random.default_rng(seed), n)
    ok, dvx, dvy, norm, closing = chain(s)
    dvx, dvy, norm, closing = dvx[ok], dvy[ok], norm[ok], closing[ok]
    # PDOF as an angle from the mean direction (continuous across +-180 deg).
    ux, uy = dvx.mean(), dvy.mean()
    origin = math.atan2(uy, ux)
    pdof = origin + np.arctan2(ux * dvy - uy * dvx, ux * dvx + uy * dvy)
    out = {"samples": n, "accepted": int(ok.sum())}
    for key, col in (("dv_cg_x", dvx), ("dv_cg_y", dvy), ("dv_cg", norm),
                     ("pdof", pdof), ("closing_speed", closing)):
        out[key] = summary(col, None)
    json.dump(out, sys.stdout, indent=1)
    print()


if __name__ == "__main__":
    main()

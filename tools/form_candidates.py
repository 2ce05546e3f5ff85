"""The candidate model forms the octave form was chosen from (docs/models.md,
"The octave form"): for each p-s landscape of a training folder
(scripts/reproduce.sh's NAME-ps-converged), the lowest mean |model -
landscape| any parameter set of each candidate reaches (robust least
squares, then Nelder-Mead from a few starts), and the mean over the scenes.
Plain python3 with numpy and scipy; reads landscape.csv and features.json.

  python3 tools/form_candidates.py reproduction
"""
import csv
import json
import os
import sys

import numpy as np
import scipy.optimize as so

CAP = 20 * np.log10(2)  # dB per bit once rounding dominates


def load(d):
    rows = list(csv.DictReader(open(os.path.join(d, "landscape.csv"))))
    l = json.load(open(os.path.join(d, "features.json"))).get("ray_length", 40)
    keep = [r for r in rows if r["SNR_dB"]]
    p = np.array([float(r["p"]) for r in keep])
    s = np.array([float(r["s"]) for r in keep])
    y = np.array([float(r["SNR_dB"]) for r in keep])
    return p, s, y, float(l)


def noise_sum(*terms):
    with np.errstate(over="ignore"):
        return -10 * np.log10(sum(10 ** (-t / 10) for t in terms))


def paper(v, p, s, l):
    kk2, km2, mk2, mm2, k3, k4, m3 = v
    n = s * l
    return np.maximum(0, np.minimum(k3 * s * s + k4 * s + m3, (kk2 * n + km2) * p + mk2 * n + mm2))


def rise(w, m2, k2, k5):
    """m2 + k2 w + k5 w^2 until the slope reaches 6.02 dB/bit, then 6.02."""
    k5 = max(k5, 1e-9)
    wc = max((CAP - k2) / (2 * k5), 0.0) if k2 < CAP else 0.0
    a = np.minimum(w, wc)
    return m2 + k2 * a + k5 * a * a + (k2 + 2 * k5 * a) * (w - a)


def candidate(noise, start, capped):
    """VI quadratic in log2 s, V in p - log2(s l); combined by min or as
    noise powers; with or without the start; a line or the capped rise."""
    def f(v, p, s, l):
        k2, m2, c0, m3, k4, k3 = v[:6]
        sigma = np.log2(s)
        w = p - np.log2(s * l) - (c0 if start else 0.0)
        vi = m3 + k4 * sigma + k3 * sigma * sigma
        v_ = rise(np.maximum(w, 0), m2, k2, v[6]) if capped else m2 + k2 * w
        out = noise_sum(vi, v_) if noise else np.minimum(vi, v_)
        if start:
            out = np.where(w >= 0, out, 0.0)
        return np.maximum(0, out)
    return f


def floor(f, starts, p, s, y, l):
    best = np.inf

    def err(v):
        return float(np.abs(f(v, p, s, l) - y).mean())
    for x0 in starts:
        cands = [np.asarray(x0, float)]
        try:
            cands.append(so.least_squares(lambda v: f(v, p, s, l) - y, x0, loss="soft_l1", max_nfev=3000).x)
        except ValueError:
            pass
        for c in cands:
            for _ in range(2):
                c = so.minimize(err, c, method="Nelder-Mead",
                                options={"maxiter": 20000, "maxfev": 20000, "xatol": 1e-5, "fatol": 1e-6}).x
            best = min(best, err(c))
    return best


CANDIDATES = [
    ("the paper's (eqs. 4-6)", paper, [[0.0007, 4.9, -0.011, -19.8, -0.106, 3.5, 34.0]]),
    ("VI in log2 s, V in log2(s l), min", candidate(False, False, False),
     [[5, 10, 0, 20, 7, 0], [6, 0, 0, 30, 6, 0]]),
    ("the same, noise powers added, with the start", candidate(True, True, False),
     [[5, 10, 0, 20, 7, 0], [6, 0, 0, 30, 6, 0]]),
    ("the octave form: the rise's slope growing to 6.02 dB/bit", candidate(True, True, True),
     [[5, 10, 0, 20, 7, 0, 0.1], [3, 5, 0, 30, 6, 0, 0.3], [6, 0, 0, 30, 6, 0, 0.01]]),
]

folder = sys.argv[1]
names = sorted(n for n in os.listdir(folder) if n.endswith("-ps-converged"))
floors = {c[0]: [] for c in CANDIDATES}
for n in names:
    p, s, y, l = load(os.path.join(folder, n))
    for name, f, starts in CANDIDATES:
        floors[name].append(floor(f, starts, p, s, y, l))
    print("%s: %s" % (n, ", ".join("%.2f" % floors[c[0]][-1] for c in CANDIDATES)), flush=True)
print("\n| candidate form (p-s, %d scenes) | floor, mean over the scenes |\n|---|---|" % len(names))
for name, _, _ in CANDIDATES:
    print("| %s | %.2f dB |" % (name, np.mean(floors[name])))

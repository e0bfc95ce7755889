"""Side-by-side benchmark of the parameter studies: flexfly vs a numpy loop, same work.

1. A 100 x 100 map over wing position x (0.20 .. 0.55) and tail position d (-3.0 .. 0.5) of the
   body-freedom flutter speed, each to 1e-6 relative (case 2, Table A, sea level):
   flexfly `sweep --param2` (all cores) against a Python loop over the 10,000 points that, per
   point, evaluates the eigenvalues of A at 601 speeds at once (batched numpy) and bisects the
   first flutter crossing with scalar eigenvalue calls.
2. A root locus at 10,000 speeds (case 1): flexfly `locus --steps 10000 --csv` against a Python
   loop of numpy eigenvalue calls writing the same CSV columns (and, for reference, one batched
   call over all speeds).

The numpy model is an independent implementation of ../shared/MODEL.md; it is checked against
`flexfly modes --json` (M, B, K) and its flutter speeds against flexfly's map (printed).

    python bench/sweep_compare.py [path/to/flexfly] [N]
    python bench/sweep_compare.py path/to/flexfly --check   # CI: 12 x 12 map, agreement only
"""
import json
import math
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
CASE2 = ROOT / "scenarios" / "paper" / "case2_x030.toml"
CASE1 = ROOT / "scenarios" / "paper" / "case1_x045.toml"
RHO = 1.225 / 515.378818  # ISA sea level, 1.225 kg/m^3 in slug/ft^3 (as flexfly)
TABLE_A = dict(sweep_deg=-30.0, beta=0.11, r0=0.61, ralpha=0.0, f=0.17, b=0.1453, omega0=68.0, l=15.0, mpa=3.8, cla=2 * math.pi)


def model(x, d, p=TABLE_A):
    """(M, B1, K0, K2, v_dc): B = V B1, K = K0 + V^2 K2, per MODEL.md."""
    lam = math.radians(p["sweep_deg"])
    s, c, t = math.sin(lam), math.cos(lam), math.tan(lam)
    beta, b, l = p["beta"], p["b"], p["l"]
    bp = beta / (1 + beta)
    ybar, zbar, e = x + s / 2, x + (b / 2) * c, p["f"] / c
    S = 2 * b * l * l
    MT = p["mpa"] * 2 * S
    mu = math.pi * RHO * S * b * l / MT
    g = math.pi * b * c / p["cla"]
    ks = p["omega0"] ** 2 * bp * 104 / 405
    M1 = np.array([[1, 0.4 * bp, 0], [0.4 * bp, 104 / 405 * bp, bp * (0.4 * zbar + 13 / 45 * s)], [0, bp * (0.4 * zbar + 13 / 45 * s), p["r0"] ** 2 / (1 + beta) + beta * (zbar + s / 2) ** 2 + bp * (s * s / 12 + p["ralpha"] ** 2 * c * c)]])
    M1[2, 0] = M1[0, 2] = 0.0
    m23 = 0.4 * (ybar + 2 / 9 * s + b / 2 * c)
    M2 = np.array([[1, 0.4, ybar + b / 2 * c], [0.4, 104 / 405, m23], [ybar + b / 2 * c, m23, ybar ** 2 + s * s / 12 + ybar * b * c + 3 / 8 * b * b * c * c]])
    M = M1 + mu * M2
    Bw = np.array([[1, 0.4, ybar + b * c + g], [0.4, 104 / 405, 0.4 * (ybar + 2 / 9 * s + b * c + g)], [ybar, 0.4 * (ybar + 2 / 9 * s), ybar ** 2 + s * s / 12 + ybar * b * c + g * (ybar + b * c)]])
    Bc = np.array([[1, 0, -d], [0, 0, 0], [-d, 0, d * d]])
    Dk = RHO * S * p["cla"] * c / MT  # D = Dk V
    Qk = RHO * S * p["cla"] * c * c / (MT * l)  # Q = Qk V^2
    B1 = Dk * (Bw + e * Bc)
    K0 = np.array([[0, 0, 0], [0, ks, 0], [0, 0, 0]])
    K2 = Qk * np.array([[0, t, (1 + e) / c], [0, t / 2, 0.4 / c], [0, t * (ybar + s / 10), (ybar - d * e) / c]])
    v_dc = math.sqrt(-2 * ks / t / Qk)
    return M, B1, K0, K2, v_dc


def state_matrices(M, B1, K0, K2, v):
    """A(V) for an array of speeds: shape (n, 6, 6)."""
    v = np.atleast_1d(v)
    Minv = np.linalg.inv(M)
    n = len(v)
    A = np.zeros((n, 6, 6))
    A[:, :3, 3:] = np.eye(3)
    A[:, 3:, :3] = -(Minv @ K0)[None] - v[:, None, None] ** 2 * (Minv @ K2)[None]
    A[:, 3:, 3:] = -v[:, None, None] * (Minv @ B1)[None]
    return A


def growth(eigs):
    """Largest real part among oscillatory roots (the flutter indicator), per row."""
    osc = np.abs(eigs.imag) > 1e-6
    return np.where(osc, eigs.real, -np.inf).max(axis=-1)


def flutter_ratio(x, d, lo=0.02, hi=3.0, steps=600, rtol=1e-6):
    M, B1, K0, K2, v_dc = model(x, d)
    r = np.linspace(lo, hi, steps + 1)
    gr = growth(np.linalg.eigvals(state_matrices(M, B1, K0, K2, r * v_dc)))
    up = np.nonzero((gr[:-1] < 0) & (gr[1:] >= 0))[0]
    if len(up) == 0:
        return None
    a, b = r[up[0]], r[up[0] + 1]
    f = lambda q: growth(np.linalg.eigvals(state_matrices(M, B1, K0, K2, q * v_dc)))[0]
    while b - a > rtol * 1e-3 * b:
        m = 0.5 * (a + b)
        if f(m) < 0:
            a = m
        else:
            b = m
    return 0.5 * (a + b)


def timed(f, n):
    ts = []
    for _ in range(n):
        t0 = time.perf_counter()
        out = f()
        ts.append(time.perf_counter() - t0)
    return statistics.median(ts), out


def check_matrices(exe):
    """The independent model equals flexfly's M, B, K (from `modes --json`)."""
    j = json.loads(subprocess.run([exe, "modes", str(CASE1), "--speed-ratio", "0.86", "--json"], check=True, capture_output=True, text=True).stdout)
    M, B1, K0, K2, v_dc = model(0.45, 0.30)
    v = 0.86 * v_dc
    worst = 0.0
    for name, mine in (("M", M), ("B", v * B1), ("K", K0 + v * v * K2)):
        worst = max(worst, np.max(np.abs(np.array(j[name]) - mine)) / np.max(np.abs(mine)))
    assert worst < 1e-8, worst
    print(f"numpy model matches flexfly's M, B, K at 0.86 V_DC to {worst:.1e} relative (V_DC = {v_dc:.2f} ft/s)")


def compare_map(exe, tmp, nx, nd):
    """flexfly's map against the numpy loop's: (points agreeing on flutter or none, max rel. diff of V_F)."""
    xs, ds = np.linspace(0.20, 0.55, nx), np.linspace(-3.0, 0.5, nd)
    args = ["--param", "aircraft.wing_position", "--from", "0.2", "--to", "0.55", "--steps", str(nx),
            "--param2", "aircraft.stabilizer_position", "--from2", "-3.0", "--to2", "0.5", "--steps2", str(nd)]
    subprocess.run([exe, "sweep", str(CASE2), *args, "--quiet", "--out", str(tmp / "check.json")], check=True)
    doc = json.loads((tmp / "check.json").read_text())
    agree, diffs = 0, [0.0]
    for idx, p in enumerate(doc["points"]):
        i, k = divmod(idx, nd)
        assert abs(p["value"] - xs[i]) < 1e-9 and abs(p["value2"] - ds[k]) < 1e-9, (p["value"], p["value2"])
        mine = next((f["speed_ratio"] for f in p["flutter"] if f["onset"]), None)
        theirs = flutter_ratio(xs[i], ds[k])
        if (mine is None) == (theirs is None):
            agree += 1
            if mine is not None:
                diffs.append(abs(mine - theirs) / theirs)
    return agree, len(doc["points"]), max(diffs)


def main():
    exe = sys.argv[1] if len(sys.argv) > 1 else str(ROOT / "target" / "release" / "flexfly")
    tmp = Path(tempfile.mkdtemp())
    if len(sys.argv) > 2 and sys.argv[2] == "--check":
        check_matrices(exe)
        agree, total, worst = compare_map(exe, tmp, 12, 12)
        print(f"independent numpy model: flutter found/absent alike at {agree} of {total} points, V_F within {worst:.1e}")
        sys.exit(0 if agree == total and worst < 1e-6 else 1)
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 3

    check_matrices(exe)

    xs, ds = np.linspace(0.20, 0.55, 100), np.linspace(-3.0, 0.5, 100)
    grid_args = ["--param", "aircraft.wing_position", "--from", "0.2", "--to", "0.55", "--steps", "100",
                 "--param2", "aircraft.stabilizer_position", "--from2", "-3.0", "--to2", "0.5", "--steps2", "100"]

    def ff_map():
        subprocess.run([exe, "sweep", str(CASE2), *grid_args, "--quiet", "--out", str(tmp / "map.json")], check=True)
        return json.loads((tmp / "map.json").read_text())

    def np_map():
        return [[flutter_ratio(x, d) for d in ds] for x in xs]

    t_ff, doc = timed(ff_map, n)
    t_np, ref = timed(np_map, 1)
    diffs, agree = [], 0
    for p in doc["points"]:
        i = int(round((p["value"] - 0.2) / 0.35 * 99))
        k = int(round((p["value2"] + 3.0) / 3.5 * 99))
        mine = next((f["speed_ratio"] for f in p["flutter"] if f["onset"]), None)
        theirs = ref[i][k]
        if (mine is None) == (theirs is None):
            agree += 1
            if mine is not None:
                diffs.append(abs(mine - theirs) / theirs)
    print(f"100 x 100 flutter map: flexfly sweep median {t_ff*1e3:.0f} ms over {n}, numpy loop {t_np*1e3:.0f} ms (1 run): ratio {t_np/t_ff:.1f}x")
    print(f"  flutter found/absent alike at {agree} of 10000 points; max relative difference of V_F {max(diffs):.1e} over {len(diffs)} points")

    M, B1, K0, K2, v_dc = model(0.45, 0.30)
    ratios = np.linspace(0.01, 1.5, 10000)

    def ff_locus():
        subprocess.run([exe, "locus", str(CASE1), "--from", "0.01", "--to", "1.5", "--steps", "10000", "--csv", str(tmp / "locus.csv")], check=True, stdout=subprocess.DEVNULL)

    def np_locus_loop():
        rows = []
        for r in ratios:
            ev = np.linalg.eigvals(state_matrices(M, B1, K0, K2, r * v_dc)[0])
            ev = ev[np.abs(ev) > 1e-8]
            ev = ev[np.lexsort((ev.real, ev.imag))]
            rows.extend((r, r * v_dc, z.real, z.imag) for z in ev)
        np.savetxt(tmp / "np_locus.csv", np.array(rows), delimiter=",", header="speed_ratio,speed,re,im", comments="")

    def np_locus_batched():
        ev = np.linalg.eigvals(state_matrices(M, B1, K0, K2, ratios * v_dc))
        return ev

    t_fl, _ = timed(ff_locus, n)
    t_nl, _ = timed(np_locus_loop, 1)
    t_nb, _ = timed(np_locus_batched, n)
    print(f"root locus, 10000 speeds: flexfly locus --csv median {t_fl*1e3:.0f} ms, numpy loop + CSV {t_nl*1e3:.0f} ms: ratio {t_nl/t_fl:.1f}x"
          f" (one batched numpy eigvals call, no CSV: {t_nb*1e3:.0f} ms)")


if __name__ == "__main__":
    main()

"""Independent check of flexfly's unsteady paper aircraft: numpy builds the 12-state system of
MODEL.md ("Unsteady aerodynamics") in its own form -- B and K split into non-circulatory,
circulatory and canard parts, two force-lag state vectors y_j' = -(b_j / tau) y_j + f with
f = B_c xi' + K_c xi -- and its eigenvalues are compared with `flexfly modes --json` (which
assembles the Roger-form rewrite with motion lag states) at several speeds.

usage: python bench/unsteady_check.py FLEXFLY_EXE
"""
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from sweep_compare import RHO, TABLE_A, model  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
SCEN = ROOT / "scenarios" / "case1_x045_unsteady.toml"
JONES = [(0.165, 0.0455), (0.335, 0.3)]


def unsteady_matrix(x, d, v, p=TABLE_A):
    M, B1, K0, K2, v_dc = model(x, d, p)
    lam = math.radians(p["sweep_deg"])
    s, c = math.sin(lam), math.cos(lam)
    b, l = p["b"], p["l"]
    ybar, e = x + s / 2, p["f"] / c
    g = math.pi * b * c / p["cla"]
    S = 2 * b * l * l
    MT = p["mpa"] * 2 * S
    D = RHO * v * S * p["cla"] * c / MT
    Q = RHO * v * v * S * p["cla"] * c * c / (MT * l)
    B = v * B1
    K = K0 + v * v * K2
    B_nc = D * np.array([[0, 0, g], [0, 0, 0.4 * g], [0, 0, g * (ybar + b * c)]])
    B_can = D * e * np.array([[1, 0, -d], [0, 0, 0], [-d, 0, d * d]])
    B_c = B - B_nc - B_can
    K_s = K0
    K_can = np.zeros((3, 3))
    K_can[0, 2] = Q / c * e
    K_can[2, 2] = -Q / c * d * e
    K_c = K - K_s - K_can
    tau = b * l / (v * c)
    direct = 1 - sum(a for a, _ in JONES)
    Mi = np.linalg.inv(M)
    A = np.zeros((12, 12))
    A[:3, 3:6] = np.eye(3)
    A[3:6, :3] = -Mi @ (K_s + K_can + direct * K_c)
    A[3:6, 3:6] = -Mi @ (B_nc + B_can + direct * B_c)
    for j, (aj, bj) in enumerate(JONES):
        o = 6 + 3 * j
        A[3:6, o:o + 3] = -Mi * (aj * bj / tau)
        A[o:o + 3, :3] = K_c
        A[o:o + 3, 3:6] = B_c
        A[o:o + 3, o:o + 3] = -np.eye(3) * (bj / tau)
    return A, v_dc


def main():
    exe = sys.argv[1]
    worst = 0.0
    for r in (0.3, 0.6, 0.8196, 1.2, 2.0):
        A, v_dc = unsteady_matrix(0.45, 0.30, r * model(0.45, 0.30)[4])
        mine = np.linalg.eigvals(A)
        j = json.loads(subprocess.run([exe, "modes", str(SCEN), "--speed-ratio", repr(r), "--json"], check=True, capture_output=True, text=True).stdout)
        theirs = np.array([complex(e["re"], e["im"]) for e in j["eigenvalues"]])
        assert len(theirs) == 12, len(theirs)
        scale = np.max(np.abs(mine))
        for z in mine:
            if abs(z) < 1e-6 * scale:
                continue  # the neutral rigid-body pair
            worst = max(worst, np.min(np.abs(theirs - z)) / scale)
    assert worst < 2e-9, worst
    print(f"unsteady 12-state eigenvalues (MODEL.md force-lag form, numpy) agree with flexfly's Roger-form assembly to {worst:.1e} of the largest root")


if __name__ == "__main__":
    main()

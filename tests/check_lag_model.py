"""Independent check of flexfly's lag-state assembly: numpy builds the motion state matrix of
a Roger-form model file from MODEL's equations (scenarios/README.md) and its eigenvalues are
compared with `flexfly modes --json` at several speeds.

usage: python tests/check_lag_model.py FLEXFLY_EXE [MODEL_SCENARIO]
"""
import json, subprocess, sys, tomllib
from pathlib import Path

import numpy as np

exe = sys.argv[1]
scen = Path(sys.argv[2] if len(sys.argv) > 2 else "scenarios/lag_section.toml")
sc = tomllib.loads(scen.read_text())
mf = tomllib.loads((scen.parent / sc["model"]["file"]).read_text())
rho = sc["flight"]["density"]
n = len(mf["dofs"])
b = mf["reference_length"]
M = np.array(mf["structure"]["mass"], float)
C = np.array(mf["structure"].get("damping", np.zeros((n, n))), float)
K = np.array(mf["structure"].get("stiffness", np.zeros((n, n))), float)
aero = mf.get("aero", {})
A0, A1, A2 = (np.array(aero.get(k, np.zeros((n, n))), float) for k in ("A0", "A1", "A2"))
poles = aero.get("lag_poles", [])
lags = [np.array(L, float) for L in aero.get("lag", [])]

worst = 0.0
for V in (5.0, 25.0, 50.0, 60.0):
    q = 0.5 * rho * V * V
    Me = M - 0.5 * rho * b * b * A2
    Ce = C - 0.5 * rho * V * b * A1
    Ke = K - q * A0
    L = len(poles)
    N = 2 * n + L * n
    A = np.zeros((N, N))
    Mi = np.linalg.inv(Me)
    A[:n, n:2 * n] = np.eye(n)
    A[n:2 * n, :n] = -Mi @ Ke
    A[n:2 * n, n:2 * n] = -Mi @ Ce
    for j, (g, Lj) in enumerate(zip(poles, lags)):
        o = 2 * n + j * n
        A[n:2 * n, o:o + n] = Mi @ (q * Lj)
        A[o:o + n, n:2 * n] = np.eye(n)
        A[o:o + n, o:o + n] = -g * V / b * np.eye(n)
    ev = np.linalg.eigvals(A)
    out = subprocess.run([exe, "modes", str(scen), "--speed", repr(V), "--json"], check=True, capture_output=True, text=True).stdout
    ff = np.array([complex(r["re"], r["im"]) for r in json.loads(out)["eigenvalues"]])
    assert len(ff) == len(ev), (len(ff), len(ev))
    scale = np.abs(ev).max()
    for e in ev:
        d = np.abs(ff - e).min() / scale
        worst = max(worst, d)
    print(f"V = {V:5.1f} m/s: {N} roots, max |flexfly - numpy| / max|root| = {max(np.abs(ff - e).min() for e in ev) / scale:.2e}")
assert worst < 1e-9, worst
print(f"lag-state assembly agrees with numpy to {worst:.1e}")

"""Independent check of `flexfly design`: python-control's lqr on the plant that numpy assembles
(tests/check_control.py's paper aircraft with the canard as an ideal surface, its loop open)
against flexfly's K, P and closed-loop roots, and the written law flown by flexfly against
numpy's eig(A - B K).

The plant is x = [xi, xi'] (xi = w/l, h/l, theta), x' = A x + B u with u the canard command in
deg: A is check_control.py's loop at zero gain, B = M^-1 F / (180/pi) on the acceleration rows.
The weighted outputs y_w = C x + D u come from check_control.py's sensor rows (an acceleration
such as load_factor reads u through xi'' = a x + m u, whence the cross weight N = C^T W D and
R = r + D^T W D).

usage: python tests/check_lqr.py FLEXFLY_EXE
"""
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import control
import numpy as np

import control_model

ROOT = Path(__file__).resolve().parent.parent
exe = sys.argv[1]
# check_control.py's model and loop, without running its checks.
ns = control_model.load(exe)
closed_loop, sensor_rows, v_dc, DEG = ns["closed_loop"], ns["sensor_rows"], ns["v_dc"], ns["DEG"]
M, B1, K0, K2, Qk, c, e, D = (ns[k] for k in ("M", "B1", "K0", "K2", "Qk", "c", "e", "D"))
CHANNELS = ["pitch", "pitch_rate", "tip_deflection", "tip_rate", "alpha", "load_factor"]
PLUNGE_ROWS = (np.array([ns["l"], 0.0, 0.0]), np.zeros(3))  # plunge = l w_l, ft


def plant(v):
    """(A, B, rows) at speed v: rows[name] = (C over x, D per deg of u)."""
    a_full = closed_loop(v, [0.0] * 6, "ideal")
    F = -(Qk * v * v / c) * e * np.array([1.0, 0.0, -D])
    m = np.linalg.solve(M, F) / DEG  # xi'' per deg of command
    b = np.zeros((6, 1))
    b[3:, 0] = m
    Cd, Cv, Ca = sensor_rows(v)
    a = a_full[3:, :]
    rows = {}
    for k, name in enumerate(CHANNELS):
        rows[name] = (np.hstack([Cd[k], Cv[k]]) + Ca[k] @ a, np.array([Ca[k] @ m]))
    rows["plunge"] = (np.hstack(PLUNGE_ROWS), np.zeros(1))
    rows["plunge_rate"] = (np.hstack(PLUNGE_ROWS[::-1]), np.zeros(1))
    return a_full, b, rows


CASES = [
    # (speed ratio, weights, state weight, control weight)
    (0.9, {"plunge": 1.0, "pitch": 1.0, "tip_deflection": 10.0}, 0.0, 1.0),
    (0.5, {"plunge": 0.1, "pitch": 2.0, "tip_rate": 0.5, "load_factor": 3.0}, 0.0, 0.3),
    (1.1, {"pitch": 1.0, "alpha": 0.5}, 1e-2, 5.0),
]
worst_k = worst_p = worst_ev = worst_flown = worst_a = worst_solver = worst_q = 0.0
with tempfile.TemporaryDirectory() as tmp:
    base = (ROOT / "scenarios" / "case1_x045.toml").read_text()
    surface = '\n[[control.surface]]\nname = "canard"\nkind = "stabilizer"\nunit = "deg"\n'
    path = Path(tmp) / "ideal.toml"
    path.write_text(base + surface)
    for ratio, weights, eps, r in CASES:
        law = Path(tmp) / "law.toml"
        cmd = [exe, "design", str(path), "--set", f"flight.speed_ratio={ratio!r}", "--json", "--out", str(law),
               "--state-weight", repr(eps), "--control-weight", repr(r)]
        for k, w in weights.items():
            cmd += ["--weight", f"{k}={w!r}"]
        d = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
        a, b, rows = plant(ratio * v_dc)
        worst_a = max(worst_a, np.abs(np.array(d["a"]) - a).max() / np.abs(a).max(),
                      np.abs(np.array(d["b"]) - b).max() / np.abs(b).max())
        Q = eps * np.eye(6)
        N = np.zeros((6, 1))
        R = r * np.eye(1)
        for k, w in weights.items():
            cw, dw = rows[k]
            Q += w * np.outer(cw, cw)
            N += w * np.outer(cw, dw)
            R += w * np.outer(dw, dw)
        K, P, E = control.lqr(a, b, Q, R, N)
        # The solver alone: python-control on flexfly's own A, B, Q, R, N.
        Ks, Ps, _ = control.lqr(*(np.array(d[k]) for k in ("a", "b", "q", "r", "n")))
        worst_solver = max(worst_solver, np.abs(np.array(d["k"]) - Ks).max() / np.abs(Ks).max(),
                           np.abs(np.array(d["p"]) - Ps).max() / np.abs(Ps).max())
        worst_q = max(worst_q, np.abs(np.array(d["q"]) - Q).max() / np.abs(Q).max(),
                      np.abs(np.array(d["n"]) - N).max() / max(np.abs(N).max(), 1e-300) if np.abs(N).max() > 0 else 0.0)
        dk = np.abs(np.array(d["k"]) - K).max() / np.abs(K).max()
        dp = np.abs(np.array(d["p"]) - P).max() / np.abs(P).max()
        ev = np.linalg.eigvals(a - b @ K)
        ours = np.array([complex(x, y) for x, y in d["closed_roots"]])
        dev = max(np.abs(ours - x).min() for x in ev) / np.abs(ev).max()
        # The written law, flown: flexfly's roots at the design speed against numpy's eig(A - B K).
        flown_sc = Path(tmp) / "flown.toml"
        flown_sc.write_text(base + "\n" + law.read_text())
        out = subprocess.run([exe, "modes", str(flown_sc), "--speed-ratio", repr(ratio), "--json"],
                             check=True, capture_output=True, text=True).stdout
        fl = np.array([complex(x["re"], x["im"]) for x in json.loads(out)["eigenvalues"]])
        assert len(fl) == len(ev), (len(fl), len(ev))
        dfl = max(np.abs(fl - x).min() for x in ev) / np.abs(ev).max()
        print(f"V = {ratio:.2f} V_DC, weights {weights}, e = {eps}, r = {r}: K python-control {np.round(K, 6).tolist()}")
        print(f"{'':17s} K to {dk:.1e}, P to {dp:.1e}, eig(A - B K) to {dev:.1e}, the written law flown to {dfl:.1e}"
              f" (first instability {d['open_loop']['kind']} {d['open_loop']['speed_ratio']} -> {d['closed_loop']['kind']} {d['closed_loop']['speed_ratio']})")
        worst_k, worst_p, worst_ev, worst_flown = max(worst_k, dk), max(worst_p, dp), max(worst_ev, dev), max(worst_flown, dfl)
        assert all(x.real < 0 for x in ev)

    # A neutral plunge the cost does not see has no stabilizing solution: exit 2 naming it.
    st = subprocess.run([exe, "design", str(path), "--weight", "pitch=1"], capture_output=True, text=True)
    assert st.returncode == 2 and "w_l" in st.stderr and "--weight" in st.stderr, (st.returncode, st.stderr)
    # A second-order actuator's states have no sensor: exit 2 naming them.
    act = path.with_name("actuator.toml")
    act.write_text(base + surface + "actuator = { natural_frequency = 125.0, damping = 0.7 }\n")
    st = subprocess.run([exe, "design", str(act), "--weight", "plunge=1", "--weight", "pitch=1"], capture_output=True, text=True)
    assert st.returncode == 2 and "canard_actuator" in st.stderr and "--sensors" in st.stderr, (st.returncode, st.stderr)
    print(f"refusals: {st.stderr.strip()[:160]}...")

print(f"plant: flexfly's A and B agree with numpy's to {worst_a:.1e} relative, Q and N to {worst_q:.1e}")
print(f"the Riccati solver alone (python-control on flexfly's A, B, Q, R, N): K and P to {worst_solver:.1e} relative")
print(f"LQR agrees with python-control: K to {worst_k:.1e}, P to {worst_p:.1e} relative (of the largest entry); "
      f"closed-loop roots to {worst_ev:.1e}; the written law flown to {worst_flown:.1e}")
# The two assemblies of the plant agree to ~2e-11, not to rounding: numpy and flexfly carry the
# paper's constants differently (their V_DC differ by 4e-10 relative), and at the same speed
# ratio A and B agree to that level. K and P, smooth functions of the plant, amplify it by the
# Riccati equation's condition (~30 here): 1e-8 covers that with room and still catches any
# wrong term (which moves K at the percent level). The solver alone, on the same matrices,
# agrees with python-control's (SLICOT's Schur method) to rounding times that condition: 1e-10.
assert worst_a < 1e-10 and worst_q < 1e-10, (worst_a, worst_q)
assert worst_solver < 1e-10, worst_solver
assert worst_k < 1e-8 and worst_p < 1e-8 and worst_ev < 1e-8 and worst_flown < 1e-8, (worst_k, worst_p, worst_ev, worst_flown)

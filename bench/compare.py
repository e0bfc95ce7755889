"""Side-by-side benchmark: flexfly vs scipy solve_ivp (DOP853) vs python-control, same work.

20 s of case 1 at 0.86 V_DC (just below flutter) from a 1 deg pitch disturbance, output at
1 kHz, rtol 1e-9, each writing the same CSV (t_s, plunge_ft, pitch_deg, tip_deflection_ft).
The state matrix A is taken from `flexfly modes --json` (M, B, K), so all three integrate the
same system. Prints medians of N runs and the ratios.

    pip install scipy control numpy
    python bench/compare.py [path/to/flexfly] [N]
"""
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
SCEN = ROOT / "scenarios" / "bench_086.toml"
L = 15.0


def state_matrix(exe):
    out = subprocess.run([exe, "modes", str(SCEN), "--json"], check=True, capture_output=True, text=True).stdout
    j = json.loads(out)
    M, B, K = (np.array(j[k]) for k in ("M", "B", "K"))
    Minv = np.linalg.inv(M)
    A = np.zeros((6, 6))
    A[:3, 3:] = np.eye(3)
    A[3:, :3] = -Minv @ K
    A[3:, 3:] = -Minv @ B
    return A


def write_csv(path, t, x):
    data = np.column_stack([t, L * x[0], np.degrees(x[2]), L * x[1]])
    np.savetxt(path, data, delimiter=",", header="t_s,plunge_ft,pitch_deg,tip_deflection_ft", comments="")


def median_time(f, n):
    ts = []
    for _ in range(n):
        t0 = time.perf_counter()
        f()
        ts.append(time.perf_counter() - t0)
    return statistics.median(ts), ts


def main():
    exe = sys.argv[1] if len(sys.argv) > 1 else str(ROOT / "target" / "release" / "flexfly")
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 5
    from scipy.integrate import solve_ivp
    import control

    A = state_matrix(exe)
    x0 = np.array([0.0, 0.0, np.radians(1.0), 0.0, 0.0, 0.0])
    t = np.arange(20001) * 1e-3
    tmp = Path(tempfile.mkdtemp())

    def flexfly():
        subprocess.run([exe, "simulate", str(SCEN), "--quiet", "--csv", str(tmp / "flexfly.csv"), "--channels", "plunge,pitch,tip_deflection"], check=True, stdout=subprocess.DEVNULL)

    def scipy_run():
        sol = solve_ivp(lambda _t, x: A @ x, (0.0, 20.0), x0, method="DOP853", t_eval=t, rtol=1e-9, atol=1e-12)
        write_csv(tmp / "scipy.csv", sol.t, sol.y)

    def control_run():
        sys_ = control.ss(A, np.zeros((6, 1)), np.eye(6), np.zeros((6, 1)))
        r = control.initial_response(sys_, T=t, X0=x0)
        write_csv(tmp / "control.csv", r.time, r.states)

    res = {}
    for name, f in [("flexfly (binary, dop853, CSV)", flexfly), ("scipy solve_ivp DOP853", scipy_run), ("python-control initial_response", control_run)]:
        f()  # warm up
        res[name] = median_time(f, n)
    ref = res["flexfly (binary, dop853, CSV)"][0]
    for name, (med, ts) in res.items():
        print(f"{name:36s} median {med*1e3:9.2f} ms over {len(ts)} runs   ratio to flexfly {med/ref:8.1f}x")
    a = np.loadtxt(tmp / "flexfly.csv", delimiter=",", skiprows=1, usecols=(0, 2))
    b = np.loadtxt(tmp / "scipy.csv", delimiter=",", skiprows=1, usecols=(0, 2))
    print(f"max |pitch difference| flexfly vs scipy: {np.max(np.abs(a[:, 1] - b[:, 1])):.2e} deg")


if __name__ == "__main__":
    main()

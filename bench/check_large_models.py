"""Independent numpy/scipy check of flexfly on random models of real size (CI runs it).

For seeded random models from bench/gen_models.py (20, 50, 100 modes; 20 and 50 modes with 4
lag poles: 40 to 300 states), numpy assembles the state matrix itself (bench/peers.py) and
checks flexfly's
  - eigenvalues (`modes --json`) against numpy.linalg.eigvals, to 1e-10 of the largest |s|;
  - flutter onset (`stability --json`, adaptive continuation) against a numpy grid of 200
    speeds bisected 60 times, to 1e-8 of the speed;
  - `exact` time history (`simulate --csv`, modal stepping) against scipy.linalg.expm(A t) x0
    at t = 0.5, 1, 2 s, to 1e-9 of the largest state;
and that the simulation says which stepping it used.

usage: python bench/check_large_models.py FLEXFLY_BINARY
"""
import csv
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
import scipy.linalg

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import gen_models  # noqa: E402
from peers import flutter_crossings, initial_state, read_scenario, state_matrix  # noqa: E402

CASES = [(20, 0), (50, 0), (100, 0), (20, 4), (50, 4)]


def run(exe, *args):
    out = subprocess.run([exe, *args], capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"flexfly {' '.join(args)} failed ({out.returncode}): {out.stderr}")
    return out.stdout


def main():
    exe = sys.argv[1]
    failures = []
    with tempfile.TemporaryDirectory() as d:
        d = Path(d)
        for n, lags in CASES:
            gen_models.generate(d, n, lags, seed=1, duration=2.0, verbose=False)
            sc = d / f"random_m{n}_l{lags}_scenario.toml"
            m, scd, rho, v = read_scenario(sc)
            a = state_matrix(m, v, rho)
            name = f"{n} modes, {lags} lags ({a.shape[0]} states)"

            ours = np.array([complex(r["re"], r["im"]) for r in json.loads(run(exe, "modes", str(sc), "--json"))["eigenvalues"]])
            theirs = np.linalg.eigvals(a)
            err = max(np.abs(theirs - x).min() for x in ours) / np.abs(theirs).max()
            back = max(np.abs(ours - x).min() for x in theirs) / np.abs(theirs).max()
            ok = len(ours) == len(theirs) and max(err, back) <= 1e-10
            print(f"{name}: eigenvalues {len(ours)} vs {len(theirs)}, worst {max(err, back):.1e} {'ok' if ok else 'FAIL'}")
            ok or failures.append(f"{name}: eigenvalues")

            st = json.loads(run(exe, "stability", str(sc), "--json"))
            f_ours = [f["speed"] for f in st["flutter"] if f["onset"]]
            f_np = [f["speed"] for f in flutter_crossings(m, rho, bisect=60) if f["onset"]]
            ok = len(f_ours) == len(f_np) and len(f_np) > 0 and all(abs(x - y) <= 1e-8 * y for x, y in zip(f_ours, f_np))
            print(f"{name}: flutter onsets flexfly {f_ours} numpy {f_np} {'ok' if ok else 'FAIL'}")
            ok or failures.append(f"{name}: flutter")

            out = d / "run.csv"
            text = json.loads(run(exe, "simulate", str(sc), "--set", "simulation.method=exact", "--quiet", "--json", "--csv", str(out)))
            stepping = text.get("stepping") or {}
            rows = list(csv.reader(out.open()))
            head, data = rows[0], np.array(rows[1:], float)
            x0 = initial_state(m, scd)
            worst = 0.0
            cols = [head.index(c) for c in m["dofs"]]
            for t in (0.5, 1.0, 2.0):
                k = int(round(t * 1000))
                exact = scipy.linalg.expm(a * data[k, 0]) @ x0
                worst = max(worst, np.abs(data[k, cols] - exact[:n]).max())
            scale = np.abs(x0[:2 * n]).max()
            ok = worst <= 1e-9 * scale and stepping.get("kind") in ("modal", "dense")
            print(f"{name}: exact vs expm worst {worst / scale:.1e} of the initial state, stepping {stepping.get('kind')} {'ok' if ok else 'FAIL'}")
            ok or failures.append(f"{name}: simulate")
    if failures:
        sys.exit("FAILED: " + "; ".join(failures))
    print("all large-model checks passed")


if __name__ == "__main__":
    main()

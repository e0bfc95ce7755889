#!/usr/bin/env python3
"""NExT-ERA over many turbulence records (README, "Identification"): case 1 at 0.8 V_F, 120 s of
Dryden turbulence per seed, 2% sensor noise, pitch and tip deflection, default settings;
prints each record's modes and the body-freedom and bending modes' bias and RMS error against
the eigenvalues. Usage: next_era_seeds.py FLEXFLY [SEEDS] (default 24)."""
import json, subprocess, sys, tempfile, os
import numpy as np

flexfly = sys.argv[1]
seeds = int(sys.argv[2]) if len(sys.argv) > 2 else 24
root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
run = lambda *a: subprocess.run([flexfly, *a], capture_output=True, text=True, check=True, cwd=root).stdout
vf = [f for f in json.loads(run("stability", "scenarios/case1_x045.toml", "--json"))["flutter"] if f["onset"]][0]["speed_ratio"]
speed = "flight.speed_ratio=%r" % (0.8 * vf)
err = {"pitch": [], "bending": []}
with tempfile.TemporaryDirectory() as d:
    for s in range(1, seeds + 1):
        csv = os.path.join(d, "t.csv")
        run("simulate", "scenarios/dryden.toml", "-q", "--set", speed, "--set", "simulation.duration=120", "--set", "gust.0.seed=%d" % s,
            "--set", "measurement.noise=0.02", "--set", "measurement.seed=%d" % s, "--channels", "pitch,tip_deflection", "--csv", csv)
        v = json.loads(run("identify", csv, "--columns", "pitch_deg,tip_deflection_ft", "--method", "next-era", "--against", "scenarios/dryden.toml", "--set", speed, "--json"))
        print(s, v["window"], " ".join("%.3f/%.4f" % (m["frequency"], m["damping_ratio"]) for m in v["modes"]))
        for p in v["against"]:
            if p["label"] in err and abs(p["frequency_error"]) < 0.1:
                err[p["label"]].append((p["frequency_error"], p["damping_ratio"] / p["eigen_damping_ratio"] - 1))
for label, e in err.items():
    e = np.array(e)
    if len(e) == 0:
        print(label, "never found"); continue
    print("%s: found in %d of %d; frequency bias %+.4f rms %.4f, within 1%%: %d; damping bias %+.3f rms %.3f, within 15%%: %d"
          % (label, len(e), seeds, e[:, 0].mean(), np.sqrt((e[:, 0] ** 2).mean()), (abs(e[:, 0]) < 0.01).sum(), e[:, 1].mean(), np.sqrt((e[:, 1] ** 2).mean()), (abs(e[:, 1]) < 0.15).sum()))

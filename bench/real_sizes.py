"""Real model sizes: flexfly against the numpy/scipy script a user would write instead.

Generates seeded random model files (bench/gen_models.py: 100 modes; 50 modes + 4 lag poles =
300 states) into a temp dir, then for each workload runs flexfly and the peer
(bench/peers.py) as subprocesses, interleaved A B A B, `--repeat` times (`--slow-repeat` for
the stability workloads), both sides timed as whole processes (start-up included; flexfly's
stdout to a temp file, progress bars off). Prints a markdown table: wall-time median (min-max)
of each side, the peer's in-process compute time, the median of the pairwise ratios
peer/flexfly against the issue's target, peak RSS of each side (/usr/bin/time), and whether
flexfly's result agrees with the peer's (flutter speed 1e-6 relative, eigenvalues 1e-8 of the
largest, simulated peaks/final values 1e-8 (exact) or 1e-6 (dopri5) of the largest peak,
Monte Carlo RMS within 5 % on every stationary output). Then the peak RSS of a streaming
`flexfly simulate --csv` of 300 states, 60 s at 1 kHz.

usage: python bench/real_sizes.py FLEXFLY_BINARY [--repeat 5] [--slow-repeat N] [--quick] [--out FILE.md]
       [--only stab100 stab300 modes exact dopri mc memory] [--keep]
(--quick: 20 modes, 10 modes + 4 lags, 5 s runs, 20 Monte Carlo seeds: a smoke test)
"""
import argparse
import json
import os
import platform
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import scipy

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import gen_models  # noqa: E402

PEER = [sys.executable, str(HERE / "peers.py")]
DRYDEN = HERE.parent / "scenarios" / "dryden.toml"


def run(cmd, tmp):
    """(wall s, peak RSS MB, stdout) of one process. The RSS comes from /usr/bin/time (a child
    forked from this Python would report at least this process's RSS); without it, None."""
    timer = ["/usr/bin/time", "-f", "%M", "-o", str(tmp / "rss")] if Path("/usr/bin/time").exists() else []
    with open(tmp / "stdout", "w+") as out, open(tmp / "stderr", "w+") as err:
        t0 = time.perf_counter()
        rc = subprocess.run(timer + [str(c) for c in cmd], stdout=out, stderr=err).returncode
        wall = time.perf_counter() - t0
        out.seek(0), err.seek(0)
        if rc != 0:
            sys.exit(f"failed ({rc}): {' '.join(map(str, cmd))}\n{err.read()[-2000:]}")
        rss = int((tmp / "rss").read_text().split()[-1]) / 1024 if timer else float("nan")
        return wall, rss, out.read()


def rel(a, b):
    return abs(a - b) / abs(b)


def check_stability(ff, peer):
    f = [x["speed"] for x in ff["flutter"] if x["onset"]]
    p = [x["speed"] for x in peer["flutter"] if x["onset"]]
    if not f or len(f) != len(p):
        return False, f"onsets flexfly {f}, peer {p}"
    d = max(rel(a, b) for a, b in zip(f, p))
    return d <= 1e-6, f"V_F {f[0]:.12g}, {d:.1e}"


def check_modes(ff, peer):
    f = np.array([complex(r["re"], r["im"]) for r in ff["eigenvalues"]])
    p = np.array([complex(*r) for r in peer["eigenvalues"]])
    if len(f) != len(p):
        return False, f"{len(f)} vs {len(p)} roots"
    d = max(np.abs(p - x).min() for x in f) / np.abs(p).max()
    return d <= 1e-8, f"{len(f)} roots, {d:.1e}"


def check_sim(tol):
    def check(ff, peer):
        peaks = {x["channel"]: x for x in ff["peaks"]}
        scale = max(peer["max_abs"])
        d = max(max(abs(peaks[c]["max_abs"] - m), abs(peaks[c]["final_value"] - fin))
                for c, m, fin in zip(peer["channels"], peer["max_abs"], peer["final"])) / scale
        return d <= tol, f"{len(peer['channels'])} channels, {d:.1e}"
    return check


def check_mc(ff, peer):
    rows = [o for o in ff["monte_carlo"]["outputs"] if o["inside"] is not None]   # stationary outputs
    d = max(rel(peer["outputs"][o["name"]], o["rms"]) for o in rows)
    ci = max((o["ci_high"] - o["ci_low"]) / 2 / o["rms"] for o in rows)
    return d <= 0.05, f"{len(rows)} outputs, max {100 * d:.1f} %; flexfly's 95 % CI +-{100 * ci:.1f} %"


def stats(xs):
    return f"{statistics.median(xs):.3g} s ({min(xs):.3g}-{max(xs):.3g})"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("flexfly")
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--slow-repeat", type=int, help="repeats of the stability workloads (default --repeat)")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", type=Path)
    ap.add_argument("--keep", action="store_true", help="keep the temp dir of models and outputs")
    ap.add_argument("--only", nargs="+", help="workload keys to run (stab100 stab300 modes exact dopri mc memory)")
    a = ap.parse_args()
    exe = str(Path(a.flexfly).resolve())
    big, lagn, dur, runs, mcdur, settle = (20, 10, 5.0, 20, 5.0, 1.0) if a.quick else (100, 50, 60.0, 200, 60.0, 10.0)
    tmp = Path(tempfile.mkdtemp(prefix="flexfly-real-sizes-"))
    print(f"models in {tmp}", file=sys.stderr)
    _, s100, fl100 = gen_models.generate(tmp, big, 0, a.seed, dur, verbose=False)
    _, s300, fl300 = gen_models.generate(tmp, lagn, 4, a.seed, dur, verbose=False)
    ss = tmp / "dryden_state_space.json"
    turb = [exe, "turbulence", str(DRYDEN), "--spectrum", "dryden", "--sigma", "5", "--scale", "1750"]
    ss.write_text(run(turb + ["--json"], tmp)[2])
    mc = ["--monte-carlo", str(runs), "--duration", str(mcdur), "--settle", str(settle), "--seed", "0", "-q", "--json", "--set", "simulation.method=exact"]
    mc_peer = ["--runs", str(runs), "--duration", str(mcdur), "--settle", str(settle), "--sigma", "5", "--scale", "1750", "--seed", "0"]
    n1, n3 = f"{big} modes", f"{lagn} modes + 4 lag poles ({2 * lagn + 4 * lagn} states)"
    sim = lambda s, m: [exe, "simulate", str(s), "--set", f"simulation.method={m}", "--json", "--quiet"]
    work = [  # key, workload, flexfly, peer, target ratio, check, slow
        ("stab100", f"`stability`, {n1}", [exe, "stability", str(s100), "--json"], ["stability", s100], 10, check_stability, True),
        ("stab300", f"`stability`, {n3}", [exe, "stability", str(s300), "--json"], ["stability", s300], 10, check_stability, True),
        ("modes", f"`modes`, {n1}", [exe, "modes", str(s100), "--json"], ["modes", s100], 0.5, check_modes, False),
        ("exact", f"`simulate` exact, {n1}, {dur:g} s at 1 kHz", sim(s100, "exact"), ["simulate-exact", s100], 10, check_sim(1e-8), False),
        ("dopri", f"`simulate` dopri5, {n1}, rtol 1e-9", sim(s100, "dopri5"), ["simulate-dopri", s100], 30, check_sim(1e-6), False),
        ("mc", f"Monte Carlo {runs} x {mcdur:g} s Dryden, paper aircraft, exact", turb + mc, ["monte-carlo", ss] + mc_peer, 10, check_mc, False),
    ]
    peer_name = {"stability": "numpy eigvals grid + bisection", "modes": "numpy.linalg.eig + sort", "simulate-exact": "scipy.signal.lsim",
                 "simulate-dopri": "solve_ivp DOP853 vectorized", "monte-carlo": "numpy, all seeds at once"}
    lines = ["| workload | flexfly median (min-max) | peer | peer median (min-max) | peer compute | ratio peer/flexfly | target | met | RSS flexfly / peer | agrees |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    notes = []
    for key, name, ff_cmd, peer_args, target, check, slow in work:
        if a.only and key not in a.only:
            continue
        reps = a.slow_repeat if (slow and a.slow_repeat) else a.repeat
        ft, pt, pc, fr, pr = [], [], [], [], []
        for _ in range(reps):                                # interleaved A B A B
            w, r, ff_out = run(ff_cmd, tmp)
            ft.append(w), fr.append(r)
            w, r, peer_out = run(PEER + [str(x) for x in peer_args] + ["--json"], tmp)
            pt.append(w), pr.append(r)
            peer = json.loads(peer_out)
            pc.append(peer["compute_s"])
            print(f"{key}: flexfly {ft[-1]:.3f} s, peer {pt[-1]:.3f} s (compute {pc[-1]:.3f} s)", file=sys.stderr)
        ok, detail = check(json.loads(ff_out), peer)
        ratio = statistics.median(p / f for p, f in zip(pt, ft))
        tgt = f">= {target:g}x faster" if target >= 1 else f"within {1 / target:g}x"
        lines.append(f"| {name} | {stats(ft)} | {peer_name[peer_args[0]]} | {stats(pt)} | {statistics.median(pc):.3g} s | {ratio:.3g} | {tgt} | "
                     f"{'yes' if ratio >= target else 'NO'} | {max(fr):.0f} / {max(pr):.0f} MB | {'yes' if ok else 'NO'} ({detail}) |")
        if key.startswith("stab"):
            fl = json.loads(ff_out)["flutter"]
            notes.append(f"- {name}: flutter onset numpy (gen_models, 200 speeds + 40 bisections) "
                         f"{[float(f['speed']) for f in (fl100 if key == 'stab100' else fl300) if f['onset']]} m/s, flexfly "
                         f"{[f['speed'] for f in fl if f['onset']]} m/s")
    if not a.only or "memory" in a.only:
        csv = tmp / "sim300.csv"
        _, rss, _ = run([exe, "simulate", str(s300), "--set", "simulation.method=exact", "--csv", str(csv), "--quiet"], tmp)
        size = csv.stat().st_size / 2**20
        csv.unlink()
        _, prss, _ = run(PEER + ["simulate-exact", str(s300), "--json"], tmp)
        notes.append(f"- memory: `flexfly simulate` exact, {n3}, {dur:g} s at 1 kHz, `--csv` streaming to a temp file "
                     f"({size:.0f} MB of CSV): peak RSS {rss:.0f} MB (scipy.signal.lsim of the same, in memory: {prss:.0f} MB)")
    head = (f"flexfly {exe}; numpy {np.__version__}, scipy {scipy.__version__}, Python {platform.python_version()}; "
            f"{os.cpu_count()} cores, load {os.getloadavg()[0]:.2f}; repeats {a.repeat} (stability {a.slow_repeat or a.repeat}); seed {a.seed}")
    text = "\n".join([head, "", *lines, "", *notes]) + "\n"
    print(text)
    if a.out:
        a.out.write_text(text)
    if not a.keep:
        shutil.rmtree(tmp)


if __name__ == "__main__":
    main()

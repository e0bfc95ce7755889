"""The Python package's call overhead, and a Monte Carlo batch from Python against the CLI.

Usage:
    python bench/python_overhead.py FLEXFLY [--calls 2000] [--rounds 5] [--runs 200] [--repeat 5]

1. `flexfly.modes(sc)` of the paper aircraft (scenarios/case1_x045.toml at 0.9 V_DC): the median
   time per call from Python against the median time of the same Rust work (labelled roots, the
   uncoupled modes and the CLI's JSON value) timed inside the extension with no Python between
   calls (`flexfly._core._modes_compute_ns`). Their difference is the binding's overhead
   (argument handling, the GIL released and taken back, the NumPy arrays, the result object);
   `modes(sc).json` is made into Python objects on first use, so it is timed apart. The two are
   timed in pairs, one call each, so a pair sees one machine load; the overhead is the median
   of the pairs' differences.
2. `flexfly.turbulence(flexfly.Scenario.load(dryden), monte_carlo=RUNS)` against
   `FLEXFLY turbulence scenarios/dryden.toml --monte-carlo RUNS -q --json` as a process, less the
   process start-up (`FLEXFLY --version`), in wall time and in CPU time (all threads; on a
   machine others load, CPU time is the steadier), interleaved, `--repeat` times each (the ratio is the
   median of the pairs' ratios, each pair under one machine load); the two results are checked
   equal (every output's Monte Carlo RMS to 1e-12).

The requirement (issue #26): overhead under 20 us per `modes` call; the batch from Python as
fast as from the CLI (ratio ~1).
"""

import argparse
import json
import resource
import statistics
import subprocess
import sys
import time
from pathlib import Path

import flexfly

ROOT = Path(__file__).resolve().parents[1]
PAPER = ROOT / "scenarios" / "case1_x045.toml"
DRYDEN = ROOT / "scenarios" / "dryden.toml"


def per_call_ns(f, calls):
    """Median wall time [ns] of `calls` calls of f."""
    t = []
    for _ in range(calls):
        t0 = time.perf_counter_ns()
        f()
        t.append(time.perf_counter_ns() - t0)
    return statistics.median(t)


def modes_overhead(calls, rounds):
    """Per call: `modes(sc)` from Python, then the same Rust work timed inside the extension
    (`_modes_compute_ns(sc, 1)`), so each pair sees the same machine load; the overhead is the
    median of the pairs' differences."""
    sc = flexfly.Scenario.load(PAPER)
    flexfly.modes(sc)  # warm up (the first call loads numpy's C API)
    py, rust, diff = [], [], []
    for _ in range(rounds * calls):
        t0 = time.perf_counter_ns()
        flexfly.modes(sc)
        t = time.perf_counter_ns() - t0
        r = flexfly._core._modes_compute_ns(sc, 1)
        py.append(t)
        rust.append(r)
        diff.append(t - r)
    with_json = per_call_ns(lambda: flexfly.modes(sc).json, calls) - per_call_ns(lambda: flexfly.modes(sc), calls)
    trivial = per_call_ns(flexfly.version, calls)
    med = [statistics.median(x) for x in (py, rust, diff)]
    q1, _, q3 = statistics.quantiles(diff, n=4)
    # The median's standard error, from the spread as if normal (IQR = 1.349 sigma).
    se = 1.2533 * (q3 - q1) / 1.349 / len(diff) ** 0.5
    print(f"modes (paper aircraft, {rounds * calls} interleaved pairs, medians):")
    print(f"  from Python        {med[0] / 1e3:9.2f} us per call")
    print(f"  Rust compute alone {med[1] / 1e3:9.2f} us per call")
    print(f"  overhead           {med[2] / 1e3:9.2f} us per call, +- {se / 1e3:.2f} (the median's standard "
          f"error; pair quartiles {q1 / 1e3:.2f} .. {q3 / 1e3:.2f}; Python / Rust {med[0] / med[1]:.4f})")
    print(f"  .json on first use {with_json / 1e3:9.2f} us more (the CLI's JSON as Python objects)")
    print(f"  a trivial call     {trivial / 1e3:9.2f} us (flexfly.version(), the floor of any call)")
    return med[2] / 1e3


def timed(f, child=False):
    """(wall [s], CPU [s], f()): the CPU time of this process's threads, or with `child` of the
    child processes f waited for (user + system)."""
    def cpu():
        r = resource.getrusage(resource.RUSAGE_CHILDREN if child else resource.RUSAGE_SELF)
        return r.ru_utime + r.ru_stime
    c0, t0 = cpu(), time.perf_counter()
    out = f()
    return time.perf_counter() - t0, cpu() - c0, out


def monte_carlo(exe, runs, repeat):
    argv = [exe, "turbulence", str(DRYDEN), "--monte-carlo", str(runs), "-q", "--json"]
    py_t, cli_t, start_t = [], [], []
    cli_doc = py_doc = None
    for _ in range(repeat):
        *t, py_doc = timed(lambda: flexfly.turbulence(flexfly.Scenario.load(DRYDEN), monte_carlo=runs))
        py_t.append(t)
        *t, out = timed(lambda: subprocess.run(argv, cwd=ROOT, capture_output=True, text=True, check=True), True)
        cli_t.append(t)
        cli_doc = json.loads(out.stdout)
        *t, _ = timed(lambda: subprocess.run([exe, "--version"], capture_output=True, check=True), True)
        start_t.append(t)
    for a, b in zip(py_doc["monte_carlo"]["outputs"], cli_doc["monte_carlo"]["outputs"]):
        assert a["name"] == b["name"] and abs(a["rms"] - b["rms"]) <= 1e-12 * abs(b["rms"]), (a, b)
    print(f"Monte Carlo turbulence, {runs} runs of scenarios/dryden.toml ({repeat} interleaved, medians; "
          "wall and CPU time):")
    ratios = []
    for k, what in enumerate(["wall", "CPU"]):
        py, cli, start = (statistics.median(x[k] for x in xs) for xs in (py_t, cli_t, start_t))
        ratio = statistics.median(p[k] / (c[k] - s[k]) for p, c, s in zip(py_t, cli_t, start_t))
        ratios.append(ratio)
        each = ", ".join(f"({p[k]:.2f}, {c[k]:.2f})" for p, c in zip(py_t, cli_t))
        print(f"  {what:4s} Python {py:7.3f} s, CLI {cli:7.3f} s, start-up {start * 1e3:5.1f} ms; ratio "
              f"Python / (CLI - start-up) {ratio:.3f} (median of the pairs'); each (Python, CLI): {each}")
    print("  (Python: Scenario.load + turbulence(monte_carlo=...), the dict included; CLI: the process, "
          "its JSON printed); the results are equal (RMS to 1e-12)")
    return ratios


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("flexfly", help="the flexfly binary (release build)")
    ap.add_argument("--calls", type=int, default=2000)
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--runs", type=int, default=200)
    ap.add_argument("--repeat", type=int, default=5)
    a = ap.parse_args()
    print(f"flexfly {flexfly.__version__}, Python {sys.version.split()[0]}")
    overhead = modes_overhead(a.calls, a.rounds)
    wall, cpu = monte_carlo(a.flexfly, a.runs, a.repeat)
    print(f"overhead {'under' if overhead < 20 else 'OVER'} 20 us; Monte Carlo ratio {wall:.3f} (wall), "
          f"{cpu:.3f} (CPU)")


if __name__ == "__main__":
    main()

"""Seeded random model files of real sizes for bench/real_sizes.py, with a scenario each.

For n modes (and L lag poles): M = I + R R^T / (4n) (SPD near identity); K = diag(omega^2),
omega log-spaced 1 .. 100 rad/s, plus a small symmetric coupling; C = 0.4 M + 2e-3 K
(Rayleigh); A0 a small symmetric random stiffness plus a skew coupling of the two modes nearest
10 rad/s (their coalescence is the flutter); A1 = aerodynamic damping (-0.5 at V_ref, per unit
of rho V b / 2); with L > 0, lag poles 0.05 .. 0.4 and small symmetric lag matrices L_j.
SI, b = 1 m, reference_speed 100 m/s, rho = 1.225. The coupling strength is solved (bisection
on a numpy eigenvalue problem) so that the flutter crossing lies at 1.1 V_ref; then the model
is checked with numpy (peers.py's assembly, the state equations of src/model/assembly.rs):
stable at 0.02 V_ref, and at least one oscillatory pair crossing the imaginary axis in flexfly's
default stability range 0.02 .. 3.0 V_ref. The numpy-predicted flutter speeds are printed.

The scenario flies the model at 0.8 V_ref for 60 s at 1 kHz from a small initial disturbance
(the method is set on the command line: `--set simulation.method=exact`).

usage: python bench/gen_models.py OUTDIR --modes 20 50 100 [--lags 0|4] [--seed 1] [--duration 60]
writes OUTDIR/random_m{n}_l{L}.toml and OUTDIR/random_m{n}_l{L}_scenario.toml
"""
import argparse
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from peers import flutter_crossings, growth, state_matrix  # noqa: E402  (the numpy assembly)

RHO, B, VREF, TARGET = 1.225, 1.0, 100.0, 1.1


def sym(rng, n):
    r = rng.uniform(-1.0, 1.0, (n, n))
    return (r + r.T) / (2.0 * np.sqrt(n))


def matrices(n, lags, seed):
    """The model's arrays, the skew A0 coupling per unit strength, and the flutter pair p."""
    rng = np.random.default_rng([seed, n, lags])
    w = np.geomspace(1.0, 100.0, n)
    d = np.diag(w)
    r = rng.uniform(-1.0, 1.0, (n, n))
    mass = np.eye(n) + r @ r.T / (4 * n)
    off = np.tril(rng.uniform(-0.05, 0.05, (n, n)), -1)
    k = np.diag(w**2) + off + off.T
    qref, dref = 0.5 * RHO * VREF**2, 0.5 * RHO * VREF * B
    m = {
        "dofs": [f"q{i}" for i in range(n)], "n": n, "b": B, "vref": VREF,
        "M": mass, "C": 0.4 * mass + 2e-3 * k, "K": k,
        "A0": 0.01 * d @ sym(rng, n) @ d / qref,
        "A1": -(0.5 * np.eye(n) + 0.05 * sym(rng, n)) / dref,
        "A2": np.zeros((n, n)),
        "poles": list(np.geomspace(0.05, 0.4, lags)) if lags else [],
    }
    m["lags"] = [-0.02 * d @ sym(rng, n) @ d / qref for _ in range(lags)]
    p = int(np.argmin(np.abs(w[:-1] - 10.0)))
    skew = np.zeros((n, n))
    skew[p, p + 1], skew[p + 1, p] = w[p] * w[p + 1] / qref, -w[p] * w[p + 1] / qref
    return m, skew, p


def with_coupling(m, skew, c):
    return m | {"A0": m["A0"] + c * skew}


def tune(m, skew, p):
    """Coupling strength c with the flutter crossing at TARGET x V_ref (bisection on log c)."""
    w1, w2 = np.sqrt(m["K"][p, p]), np.sqrt(m["K"][p + 1, p + 1])
    c0 = (w2**2 - w1**2) / (2 * w1 * w2 * TARGET**2)      # undamped coalescence at TARGET
    h = lambda c: growth(with_coupling(m, skew, c), TARGET * VREF, RHO)[0]
    lo, hi = c0, c0
    while h(lo) > 0:
        lo /= 2
    while h(hi) < 0:
        hi *= 2
    for _ in range(40):
        mid = np.sqrt(lo * hi)
        lo, hi = (mid, hi) if h(mid) < 0 else (lo, mid)
    return hi


def toml_matrix(a):
    return "[" + ", ".join("[" + ", ".join(repr(float(x)) for x in row) + "]" for row in a) + "]"


def write_model(path, m, n, lags, seed):
    s = [f'name = "random {n} modes, {lags} lag poles (seed {seed})"',
         'description = "bench/gen_models.py: random stable model, coalescence flutter near 1.1 V_ref"',
         'units = "si"', f"reference_length = {B!r}", f"reference_speed = {VREF!r}",
         "dofs = [" + ", ".join(f'"{x}"' for x in m["dofs"]) + "]", "", "[structure]",
         f"mass = {toml_matrix(m['M'])}", f"damping = {toml_matrix(m['C'])}", f"stiffness = {toml_matrix(m['K'])}",
         "", "[aero]", f"A0 = {toml_matrix(m['A0'])}", f"A1 = {toml_matrix(m['A1'])}"]
    if lags:
        s += ["lag_poles = [" + ", ".join(repr(float(g)) for g in m["poles"]) + "]",
              "lag = [" + ", ".join(toml_matrix(lj) for lj in m["lags"]) + "]"]
    path.write_text("\n".join(s) + "\n")


def write_scenario(path, model_name, n, lags, p, duration):
    path.write_text(f'''name = "random {n} modes, {lags} lag poles at 0.8 V_ref, released from a small disturbance"
[model]
file = "{model_name}"
[flight]
density = {RHO!r}
speed_ratio = 0.8
[initial]
q0 = 0.01
q{p} = 0.01
q{p + 1}_rate = 0.1
[simulation]
duration = {duration!r}
output_rate = 1000.0
''')


def generate(outdir, n, lags, seed=1, duration=60.0, verbose=True):
    """Writes one model and its scenario; returns (model path, scenario path, numpy flutter crossings)."""
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    m, skew, p = matrices(n, lags, seed)
    m = with_coupling(m, skew, tune(m, skew, p))
    low = np.linalg.eigvals(state_matrix(m, 0.02 * VREF, RHO))
    assert low.real.max() < 0, f"unstable at 0.02 V_ref: max Re = {low.real.max()}"
    fl = flutter_crossings(m, RHO)
    assert any(f["onset"] for f in fl), "no flutter crossing in 0.02 .. 3.0 V_ref"
    stem = f"random_m{n}_l{lags}"
    model, scen = outdir / f"{stem}.toml", outdir / f"{stem}_scenario.toml"
    write_model(model, m, n, lags, seed)
    write_scenario(scen, model.name, n, lags, p, duration)
    if verbose:
        for f in fl:
            print(f"{stem}: {2 * n + n * lags} states, numpy flutter {'onset' if f['onset'] else 'end'} at V = {f['speed']:.10g} m/s "
                  f"({f['speed'] / VREF:.8f} V_ref), omega = {f['frequency']:.6g} rad/s (modes q{p}, q{p + 1})")
    return model, scen, fl


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("outdir")
    ap.add_argument("--modes", type=int, nargs="+", default=[20, 50, 100])
    ap.add_argument("--lags", type=int, default=0)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--duration", type=float, default=60.0)
    ap.add_argument("--json", action="store_true", help="print the numpy flutter crossings as JSON")
    a = ap.parse_args()
    res = {}
    for n in a.modes:
        model, _, fl = generate(a.outdir, n, a.lags, a.seed, a.duration, verbose=not a.json)
        res[model.name] = fl
    if a.json:
        print(json.dumps(res))


if __name__ == "__main__":
    main()

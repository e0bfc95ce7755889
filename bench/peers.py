"""The peer side of bench/real_sizes.py: what a numpy/scipy user writes instead of flexfly.

Each workload reads the same input flexfly does (a model-file scenario, TOML via tomllib),
assembles the first-order state matrix in numpy from the equations of scenarios/README.md
(x = [xi; xi'; x_1 .. x_L], src/model/assembly.rs), computes the answer and prints a summary
(`--json`: a document real_sizes.py cross-checks against flexfly's, with `compute_s`, the
in-process time from reading the input to the result):

    stability SCENARIO      numpy eigvals on a 200-speed grid over flexfly's default range
                            (0.02 .. 3.0 x reference_speed) + 40 bisection steps on the largest
                            real part of the oscillatory roots at every sign change
    modes SCENARIO          numpy.linalg.eig at the scenario speed, roots sorted by frequency
    simulate-exact SCENARIO scipy.signal.lsim (interp=False: zero-order hold, exact for no
                            input) of the initial-condition response; outputs every DOF and rate
    simulate-dopri SCENARIO scipy.integrate.solve_ivp DOP853, rtol 1e-9, atol 1e-12,
                            vectorized, t_eval = the output grid
    monte-carlo SS.json     N Dryden runs at once: the aircraft (A, g, output rows from
                            `flexfly turbulence --json`) and the Dryden shaping filter as one
                            system, discretized exactly (Van Loan), x_{k+1} = Phi x_k + Qd^1/2 n_k
                            for a (states x seeds) array; RMS per output after `--settle` s

usage: python bench/peers.py WORKLOAD INPUT [--json] [--runs N --duration S --settle S
       --sigma U --scale L --seed K]      (needs numpy and scipy only)
"""
import argparse
import json
import sys
import time
import tomllib
from pathlib import Path

import numpy as np


def read_scenario(path):
    """(model dict of arrays, scenario dict, density, speed) of a model-file scenario."""
    path = Path(path)
    sc = tomllib.loads(path.read_text())
    mf = tomllib.loads((path.parent / sc["model"]["file"]).read_text())
    n = len(mf["dofs"])
    z = np.zeros((n, n))
    st, ae = mf["structure"], mf.get("aero", {})
    m = {
        "dofs": mf["dofs"], "n": n, "b": mf["reference_length"], "vref": mf.get("reference_speed"),
        "M": np.array(st["mass"], float), "C": np.array(st.get("damping", z), float), "K": np.array(st.get("stiffness", z), float),
        "A0": np.array(ae.get("A0", z), float), "A1": np.array(ae.get("A1", z), float), "A2": np.array(ae.get("A2", z), float),
        "poles": list(ae.get("lag_poles", [])), "lags": [np.array(x, float) for x in ae.get("lag", [])],
    }
    fl = sc["flight"]
    v = fl["speed"] if "speed" in fl else fl["speed_ratio"] * m["vref"]
    return m, sc, fl["density"], v


def state_matrix(m, v, rho):
    """Motion state matrix at speed v: x' = A x, x = [xi; xi'; x_1 .. x_L] (2n + nL states)."""
    n, b, q = m["n"], m["b"], 0.5 * rho * v * v
    minv = np.linalg.inv(m["M"] - 0.5 * rho * b * b * m["A2"])
    nl = len(m["poles"])
    a = np.zeros((2 * n + nl * n,) * 2)
    a[:n, n:2 * n] = np.eye(n)
    a[n:2 * n, :n] = -minv @ (m["K"] - q * m["A0"])
    a[n:2 * n, n:2 * n] = -minv @ (m["C"] - 0.5 * rho * v * b * m["A1"])
    for j, (g, lj) in enumerate(zip(m["poles"], m["lags"])):
        o = 2 * n + j * n
        a[n:2 * n, o:o + n] = minv @ (q * lj)
        a[o:o + n, n:2 * n] = np.eye(n)
        a[o:o + n, o:o + n] = -g * v / b * np.eye(n)
    return a


def growth(m, v, rho):
    """Largest real part of the oscillatory roots at v, and that root's frequency."""
    ev = np.linalg.eigvals(state_matrix(m, v, rho))
    osc = ev[np.abs(ev.imag) > 1e-9 * np.maximum(1.0, np.abs(ev))]
    i = np.argmax(osc.real)
    return osc[i].real, abs(osc[i].imag)


def flutter_crossings(m, rho, lo=0.02, hi=3.0, steps=200, bisect=40):
    """Every sign change of `growth` on `steps` speeds from lo to hi x reference_speed, each
    bisected `bisect` times: [{speed, onset, frequency}]."""
    speeds = np.linspace(lo, hi, steps) * m["vref"]
    g = [growth(m, v, rho)[0] for v in speeds]
    out = []
    for i in range(steps - 1):
        if (g[i] < 0) != (g[i + 1] < 0):
            a, b, ga = speeds[i], speeds[i + 1], g[i]
            for _ in range(bisect):
                c = 0.5 * (a + b)
                gc = growth(m, c, rho)[0]
                a, b, ga = (c, b, gc) if (gc < 0) == (ga < 0) else (a, c, ga)
            v = 0.5 * (a + b)
            out.append({"speed": v, "onset": bool(g[i] < 0), "frequency": growth(m, v, rho)[1]})
    return out


def stability(path):
    m, _, rho, _ = read_scenario(path)
    return {"flutter": flutter_crossings(m, rho)}


def modes(path):
    m, _, rho, v = read_scenario(path)
    w, _shapes = np.linalg.eig(state_matrix(m, v, rho))
    order = np.lexsort((w.real, w.imag, np.abs(w.imag)))
    w = w[order]
    return {"speed": v, "eigenvalues": [[x.real, x.imag] for x in w]}


def initial_state(m, sc):
    """Initial coordinates and rates by DOF name (`q3`, `q3_rate`); lag states at zero."""
    x0 = np.zeros(2 * m["n"] + len(m["poles"]) * m["n"])
    for k, val in sc.get("initial", {}).items():
        i = m["dofs"].index(k.removesuffix("_rate"))
        x0[i + m["n"] * k.endswith("_rate")] = val
    return x0


def peaks(names, t, y):
    """Per channel: max |y|, its time and the final value (flexfly's peak table)."""
    k = np.argmax(np.abs(y), axis=0)
    cols = np.arange(y.shape[1])
    return {"channels": names, "max_abs": np.abs(y[k, cols]).tolist(), "t_s": t[k].tolist(), "final": y[-1].tolist()}


def sim_setup(path):
    m, sc, rho, v = read_scenario(path)
    s = sc.get("simulation", {})
    steps = int(round(s.get("duration", 10.0) * s.get("output_rate", 1000.0)))
    t = np.arange(steps + 1) / s.get("output_rate", 1000.0)
    names = m["dofs"] + [d + "_rate" for d in m["dofs"]]
    return m, state_matrix(m, v, rho), initial_state(m, sc), t, names


def simulate_exact(path):
    from scipy import signal
    m, a, x0, t, names = sim_setup(path)
    ns, no = a.shape[0], 2 * m["n"]
    sys_ = signal.StateSpace(a, np.zeros((ns, 1)), np.eye(no, ns), np.zeros((no, 1)))
    _, y, _ = signal.lsim(sys_, np.zeros(len(t)), t, X0=x0, interp=False)
    return peaks(names, t, y)


def simulate_dopri(path):
    from scipy.integrate import solve_ivp
    m, a, x0, t, names = sim_setup(path)
    sol = solve_ivp(lambda _t, x: a @ x, (0.0, t[-1]), x0, method="DOP853", rtol=1e-9, atol=1e-12, vectorized=True, t_eval=t)
    return peaks(names, t, sol.y[:2 * m["n"]].T) | {"nfev": int(sol.nfev)}


def monte_carlo(path, runs, duration, settle, sigma, scale, seed, dt=1e-3):
    """RMS of every output over `runs` Dryden runs from rest (filter state stationary)."""
    from scipy.linalg import expm, solve_continuous_lyapunov
    ss = json.loads(Path(path).read_text())
    a, g, v = np.array(ss["state_space"]["a"]), np.array(ss["state_space"]["g"]), ss["speed"]
    names = [o[0] for o in ss["state_space"]["outputs"]]
    tc = scale / v                                         # Dryden filter z' = F z + e2 n, w = cw z
    f = np.array([[0.0, 1.0], [-1.0 / tc**2, -2.0 / tc]])
    cw = sigma * np.sqrt(tc) / tc**2 * np.array([1.0, np.sqrt(3.0) * tc])
    n, na = len(g), len(g) + 2
    big = np.zeros((na, na)); big[:n, :n] = a; big[:n, n:] = np.outer(g, cw); big[n:, n:] = f
    vl = np.zeros((2 * na, 2 * na)); vl[:na, :na] = -big * dt; vl[na - 1, -1] = dt; vl[na:, na:] = big.T * dt
    e = expm(vl)                                           # Van Loan: Phi and the noise covariance
    phi = e[na:, na:].T
    qd = phi @ e[:na, na:]
    lam, u = np.linalg.eigh((qd + qd.T) / 2)
    qs = u * np.sqrt(np.clip(lam, 0.0, None))
    pz = solve_continuous_lyapunov(f, -np.outer([0, 1], [0, 1]))
    rows = np.array([np.concatenate([c, d * cw]) for _, c, d in ss["state_space"]["outputs"]])
    rng = np.random.default_rng(seed)
    x = np.zeros((na, runs)); x[n:] = np.linalg.cholesky(pz) @ rng.standard_normal((2, runs))
    first, total, chunk = int(round(settle / dt)), int(round((settle + duration) / dt)), 1000
    acc = np.zeros((len(rows), runs))
    for k0 in range(0, total, chunk):
        noise = rng.standard_normal((min(chunk, total - k0), na, runs))
        for k, nk in enumerate(noise, start=k0 + 1):
            x = phi @ x + qs @ nk
            if k > first:
                acc += (rows @ x) ** 2
    ms = acc / (total - first)
    return {"runs": runs, "outputs": {nm: float(np.sqrt(ms[i].mean())) for i, nm in enumerate(names)}}


WORKLOADS = {"stability": stability, "modes": modes, "simulate-exact": simulate_exact, "simulate-dopri": simulate_dopri, "monte-carlo": monte_carlo}


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("workload", choices=WORKLOADS)
    p.add_argument("input")
    p.add_argument("--json", action="store_true")
    p.add_argument("--runs", type=int, default=200)
    p.add_argument("--duration", type=float, default=60.0)
    p.add_argument("--settle", type=float, default=10.0)
    p.add_argument("--sigma", type=float, default=5.0)
    p.add_argument("--scale", type=float, default=1750.0)
    p.add_argument("--seed", type=int, default=0)
    a = p.parse_args()
    t0 = time.perf_counter()
    if a.workload == "monte-carlo":
        res = monte_carlo(a.input, a.runs, a.duration, a.settle, a.sigma, a.scale, a.seed)
    else:
        res = WORKLOADS[a.workload](a.input)
    res["compute_s"] = time.perf_counter() - t0
    if a.json:
        json.dump(res, sys.stdout)
        print()
    else:
        short = {k: (v if not isinstance(v, list) or len(v) <= 8 else f"[{len(v)} values]") for k, v in res.items()}
        print(json.dumps(short, indent=1))


if __name__ == "__main__":
    main()

"""Independent check of flexfly's closed control loop on the paper aircraft: numpy assembles the
loop in first-order form from the model's equations (docs/model.md, docs/control.md) and its
eigenvalues and flutter speed are compared with flexfly's.

The plant is bench/sweep_compare.py's numpy implementation of the paper model (M, B, K). The
canard deflection delta [rad] enters as the force F = -(Q/c) e [1, 0, -d] delta. The sensors
are pitch [deg], pitch_rate [deg/s], tip_deflection [ft], tip_rate [ft/s], alpha [deg] and
load_factor [g], the law u = -G y [deg], and the actuator either second order
(delta'' = w^2 (u_c - delta) - 2 z w delta', states [xi, xi', delta, delta']) or ideal
(delta = u_c, solved with xi'' = a + m delta as an algebraic loop: a different route from
flexfly's, which moves the feedback into M, C, K).

usage: python tests/check_control.py FLEXFLY_EXE
"""
import json
import math
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "bench"))
from sweep_compare import RHO, TABLE_A, model  # noqa: E402

exe = sys.argv[1]
X, D = 0.45, 0.30
DEG = 180.0 / math.pi
G0 = 9.80665 / 0.3048
W, Z = 125.0, 0.7
SENSORS = ["pitch", "pitch_rate", "tip_deflection", "tip_rate", "alpha", "load_factor"]
GAIN = [0.3, 0.04, -0.5, 0.02, 0.2, -0.6]  # deg per sensor unit: every kind of row fed back

M, B1, K0, K2, v_dc = model(X, D)
lam = math.radians(TABLE_A["sweep_deg"])
c, l = math.cos(lam), TABLE_A["l"]
e = TABLE_A["f"] / c
S = 2 * TABLE_A["b"] * l * l
MT = TABLE_A["mpa"] * 2 * S
Qk = RHO * S * TABLE_A["cla"] * c * c / (MT * l)  # Q = Qk V^2


def sensor_rows(v):
    """The six sensors' rows at speed v: y = Cd xi + Cv xi' + Ca xi''."""
    Cd = np.zeros((6, 3))
    Cv = np.zeros((6, 3))
    Ca = np.zeros((6, 3))
    Cd[0, 2] = DEG
    Cv[1, 2] = DEG
    Cd[2, 1] = l
    Cv[3, 1] = l
    Cd[4, 2] = DEG
    Cv[4, 0] = DEG * l / v
    Ca[5, 0] = -l / G0
    return Cd, Cv, Ca


def closed_loop(v, gain, actuator):
    """The closed-loop state matrix at speed v: [xi, xi', (delta, delta')]."""
    B, K = v * B1, K0 + v * v * K2
    F = -(Qk * v * v / c) * e * np.array([1.0, 0.0, -D])
    Mi = np.linalg.inv(M)
    Cd, Cv, Ca = sensor_rows(v)
    g = np.array(gain) / DEG  # rad of command per sensor unit
    # xi'' = a + m delta with a = -Mi K xi - Mi B xi' (rows over [xi, xi']).
    a = np.hstack([-Mi @ K, -Mi @ B])
    m = Mi @ F
    yrow = np.hstack([Cd, Cv]) + Ca @ a  # y over [xi, xi'], plus Ca m per unit delta
    if actuator == "ideal":
        # delta = -g (yrow x + Ca m delta)  =>  delta (1 + g Ca m) = -g yrow x
        dl = -(g @ yrow) / (1.0 + g @ Ca @ m)
        A = np.zeros((6, 6))
        A[:3, 3:] = np.eye(3)
        A[3:, :] = a + np.outer(m, dl)
        return A
    A = np.zeros((8, 8))
    A[:3, 3:6] = np.eye(3)
    A[3:6, :6] = a
    A[3:6, 6] = m
    A[6, 7] = 1.0
    u_c = -(g @ yrow)  # command over [xi, xi'] ...
    u_d = -(g @ Ca @ m)  # ... and per unit delta
    A[7, :6] = W * W * u_c
    A[7, 6] = W * W * (u_d - 1.0)
    A[7, 7] = -2 * Z * W
    return A


def scenario(dirname, gain, actuator):
    base = (ROOT / "scenarios" / "case1_x045.toml").read_text()
    act = f"actuator = {{ natural_frequency = {W}, damping = {Z} }}\n" if actuator == "second_order" else ""
    text = base + (
        "\n[[control.surface]]\nname = \"canard\"\nkind = \"stabilizer\"\nunit = \"deg\"\n" + act
        + "\n[control.law]\nkind = \"gain\"\nsensors = " + json.dumps(SENSORS)
        + "\ngain = [" + json.dumps(gain) + "]\n"
    )
    p = Path(dirname) / f"loop_{actuator}.toml"
    p.write_text(text)
    return p


def flexfly_roots(path, ratio):
    out = subprocess.run([exe, "modes", str(path), "--speed-ratio", repr(ratio), "--json"], check=True, capture_output=True, text=True).stdout
    return np.array([complex(r["re"], r["im"]) for r in json.loads(out)["eigenvalues"]])


def growth(A):
    ev = np.linalg.eigvals(A)
    osc = np.abs(ev.imag) > 1e-6 * np.abs(ev).max()
    return ev[osc].real.max() if osc.any() else -np.inf


def flutter_ratio(gain, actuator, lo=0.3, hi=2.0, steps=340):
    r = np.linspace(lo, hi, steps + 1)
    gr = [growth(closed_loop(x * v_dc, gain, actuator)) for x in r]
    up = [i for i in range(steps) if gr[i] < 0 <= gr[i + 1]]
    if not up:
        return None
    a, b = r[up[0]], r[up[0] + 1]
    while b - a > 1e-12:
        mid = 0.5 * (a + b)
        if growth(closed_loop(mid * v_dc, gain, actuator)) < 0:
            a = mid
        else:
            b = mid
    return 0.5 * (a + b)


worst = 0.0
with tempfile.TemporaryDirectory() as tmp:
    for actuator in ("second_order", "ideal"):
        path = scenario(tmp, GAIN, actuator)
        for ratio in (0.5, 0.86, 1.1):
            ev = np.linalg.eigvals(closed_loop(ratio * v_dc, GAIN, actuator))
            ff = flexfly_roots(path, ratio)
            assert len(ff) == len(ev), (actuator, ratio, len(ff), len(ev))
            scale = np.abs(ev).max()
            d = max(np.abs(ff - x).min() for x in ev) / scale
            worst = max(worst, d)
            print(f"{actuator:12s} V = {ratio:4.2f} V_DC: {len(ev)} roots, max |flexfly - numpy| / max|root| = {d:.1e}")
        ref = flutter_ratio(GAIN, actuator)
        out = subprocess.run([exe, "stability", str(path), "--json"], check=True, capture_output=True, text=True).stdout
        fl = [f for f in json.loads(out)["flutter"] if f["onset"]]
        got = fl[0]["speed_ratio"] if fl else None
        print(f"{actuator:12s} closed-loop flutter onset: numpy {ref}, flexfly {got} V_DC")
        assert (ref is None) == (got is None), (ref, got)
        if ref is not None:
            assert abs(got - ref) < 1e-7 * ref, (got, ref)

# A model file's [[control]] with every Roger column (B0, B1, B2, one lag column per pole) on
# scenarios/models/lag_section.toml (the lag-state typical section), a second-order actuator
# and a law on an output and a coordinate rate: numpy's first-order assembly with the
# control's own lag states xd_j' = -r_j xd_j + delta'.
import tomllib  # noqa: E402

MODEL = ROOT / "scenarios" / "models" / "lag_section.toml"
mf = tomllib.loads(MODEL.read_text())
FLAP = dict(B0=[-2.0, -0.35], B1=[-0.8, -0.05], B2=[-0.1, 0.02], lag=[[0.3, -0.04], [0.5, -0.07]])
WF, ZF = 60.0, 0.6
LAW = (["pitch_deg", "plunge_mm", "pitch_rate"], [0.4, -0.02, 0.3])  # deg per deg, mm, rad/s


def file_loop(V, rho):
    n = 2
    b = mf["reference_length"]
    M = np.array(mf["structure"]["mass"])
    K = np.array(mf["structure"]["stiffness"])
    A0, A1 = (np.array(mf["aero"][k]) for k in ("A0", "A1"))
    poles, lags = mf["aero"]["lag_poles"], [np.array(x) for x in mf["aero"]["lag"]]
    q = 0.5 * rho * V * V
    B0, B1, B2 = (np.array(FLAP[k]) for k in ("B0", "B1", "B2"))
    Ld = [np.array(x) for x in FLAP["lag"]]
    Me, Ce, Ke = M, -0.5 * rho * V * b * A1, K - q * A0
    Mi = np.linalg.inv(Me)
    # states: xi (2), xi' (2), x_1, x_2 (2 each), delta, delta', xd_1, xd_2
    N = 12
    I_d, I_r = 8, 9
    cmd = np.zeros(N)  # u_c [rad] over the states: -k G y
    k = math.pi / 180.0
    cmd[1] = -k * LAW[1][0] * DEG  # pitch_deg = DEG * theta
    cmd[0] = -k * LAW[1][1] * 1000.0  # plunge_mm = 1000 h
    cmd[3] = -k * LAW[1][2]  # pitch_rate = theta'
    dd = WF * WF * cmd  # delta'' over the states ...
    dd[I_d] -= WF * WF
    dd[I_r] -= 2 * ZF * WF
    A = np.zeros((N, N))
    A[0:2, 2:4] = np.eye(2)
    force = np.zeros((n, N))  # the right-hand side over the states
    force[:, 0:2] = -Ke
    force[:, 2:4] = -Ce
    for j, (g, L) in enumerate(zip(poles, lags)):
        force[:, 4 + 2 * j:6 + 2 * j] = q * L
        A[4 + 2 * j:6 + 2 * j, 2:4] = np.eye(2)
        A[4 + 2 * j:6 + 2 * j, 4 + 2 * j:6 + 2 * j] = -g * V / b * np.eye(2)
    force[:, I_d] += q * B0
    force[:, I_r] += q * (b / V) * B1
    force += np.outer(q * (b / V) ** 2 * B2, dd)
    for j, (g, L) in enumerate(zip(poles, Ld)):
        force[:, 10 + j] += q * L
        A[10 + j, I_r] = 1.0
        A[10 + j, 10 + j] = -g * V / b
    A[2:4, :] = Mi @ force
    A[I_d, I_r] = 1.0
    A[I_r, :] = dd
    return A


with tempfile.TemporaryDirectory() as tmp:
    t = Path(tmp)
    ctl = "\n[[control]]\nname = \"flap\"\nunit = \"rad\"\n" + "".join(
        f"{k} = {json.dumps(FLAP[k])}\n" for k in ("B0", "B1", "B2", "lag"))
    text = MODEL.read_text().replace("\n[geometry]", ctl + "\n[geometry]")
    (t / "models").mkdir()
    (t / "models" / "lag_section.toml").write_text(text)
    scen = (ROOT / "scenarios" / "lag_section.toml").read_text() + (
        "\n[[control.surface]]\nname = \"flap\"\nkind = \"flap\"\nunit = \"deg\"\n"
        f"actuator = {{ natural_frequency = {WF}, damping = {ZF} }}\n"
        "\n[control.law]\nkind = \"gain\"\nsensors = " + json.dumps(LAW[0]) + "\ngain = [" + json.dumps(LAW[1]) + "]\n")
    (t / "loop.toml").write_text(scen)
    rho = 1.225
    for V in (10.0, 25.0, 40.0):
        ev = np.linalg.eigvals(file_loop(V, rho))
        out = subprocess.run([exe, "modes", str(t / "loop.toml"), "--speed", repr(V), "--json"], check=True, capture_output=True, text=True).stdout
        ff = np.array([complex(r["re"], r["im"]) for r in json.loads(out)["eigenvalues"]])
        assert len(ff) == len(ev), (len(ff), len(ev))
        scale = np.abs(ev).max()
        d = max(np.abs(ff - x).min() for x in ev) / scale
        worst = max(worst, d)
        print(f"model file   V = {V:4.1f} m/s: {len(ev)} roots, max |flexfly - numpy| / max|root| = {d:.1e}")
    # A first-order actuator on this control is refused (exit 2, naming the key): its B1, B2
    # and lag columns need delta' as a coordinate's rate.
    (t / "fo.toml").write_text(scen.replace(f"actuator = {{ natural_frequency = {WF}, damping = {ZF} }}", "actuator = { time_constant = 0.02 }"))
    bad = subprocess.run([exe, "modes", str(t / "fo.toml")], capture_output=True, text=True)
    assert bad.returncode == 2 and "`control.surface[0].actuator.time_constant`: expected a second-order actuator" in bad.stderr, (bad.returncode, bad.stderr)
    print("model file   a first-order actuator on a control with B1, B2 and lag columns: refused (exit 2)")

# A state-space law (two controller states, reading all six sensors) on the second-order
# actuator: numpy's first-order assembly with the states x_c' = A_c x_c + B_c y as they are;
# flexfly carries x_c as the velocities of neutral coordinates, so it has one more root at
# s = 0 per state.
AC = np.array([[-20.0, 3.0], [0.0, -5.0]])
BC = np.array([[0.5, 0.01, -1.0, 0.02, 0.3, 0.0], [0.0, 0.05, 2.0, 0.0, -0.2, 0.1]])
CC = np.array([[1.0, -0.5]])
DC = np.array([[0.2, 0.02, -0.3, 0.01, 0.1, -0.3]])


def state_space_loop(v):
    A8 = closed_loop(v, [0.0] * 6, "second_order")
    # Sensor rows over the 8 states (xi'' from A8's rows; delta's force rides on them).
    Cd, Cv, Ca = sensor_rows(v)
    yrow = np.hstack([Cd, Cv, np.zeros((6, 2))]) + Ca @ A8[3:6, :]
    nc = AC.shape[0]
    A = np.zeros((8 + nc, 8 + nc))
    A[:8, :8] = A8
    k = 1.0 / DEG
    # u_c [rad] = -k (C_c x_c + D y); the actuator row gains W^2 u_c.
    A[7, :8] += -W * W * k * (DC @ yrow)[0]
    A[7, 8:] += -W * W * k * CC[0]
    A[8:, :8] = BC @ yrow
    A[8:, 8:] = AC
    return A


def mat(m):
    return "[" + ", ".join(json.dumps(list(map(float, r))) for r in m) + "]"


with tempfile.TemporaryDirectory() as tmp:
    base = (ROOT / "scenarios" / "case1_x045.toml").read_text()
    text = base + (
        "\n[[control.surface]]\nname = \"canard\"\nkind = \"stabilizer\"\nunit = \"deg\"\n"
        f"actuator = {{ natural_frequency = {W}, damping = {Z} }}\n"
        "\n[control.law]\nkind = \"state_space\"\nsensors = " + json.dumps(SENSORS)
        + f"\nA = {mat(AC)}\nB = {mat(BC)}\nC = {mat(CC)}\nD = {mat(DC)}\n")
    path = Path(tmp) / "ss.toml"
    path.write_text(text)
    for ratio in (0.5, 0.86, 1.1):
        ev = np.linalg.eigvals(state_space_loop(ratio * v_dc))
        ff = flexfly_roots(path, ratio)
        scale = np.abs(ev).max()
        nz_ff = ff[np.abs(ff) > 1e-6 * scale]
        nz_ev = ev[np.abs(ev) > 1e-6 * scale]
        assert len(ff) == len(ev) + AC.shape[0], (len(ff), len(ev))
        assert len(nz_ff) == len(nz_ev), (nz_ff, nz_ev)
        d = max(np.abs(nz_ff - x).min() for x in nz_ev) / scale
        worst = max(worst, d)
        print(f"state-space  V = {ratio:4.2f} V_DC: {len(nz_ev)} non-zero roots, {len(ff) - len(nz_ff)} at 0 (numpy {len(ev) - len(nz_ev)}), max |flexfly - numpy| / max|root| = {d:.1e}")


# A sensor delay (control.law.delay, delay_order): numpy builds each sensor's (n, n) Pade
# filter of e^{-s tau} itself, from scipy's Pade approximant of the Taylor series of e^{-x}
# (x = s tau) realized by scipy's tf2ss, and assembles the loop in first-order form with the
# filters' states as they are: x_f' = A_f x_f + B_f y, y_d = C_f x_f + D_f y, the law reading
# y_d. flexfly composes the filters into a state-space law whose states are velocities of
# neutral coordinates: one more root at s = 0 per filter state (and per law state).
from scipy.interpolate import pade  # noqa: E402
from scipy.signal import tf2ss  # noqa: E402


def pade_filter(tau, n):
    taylor = [(-1.0) ** k / math.factorial(k) for k in range(2 * n + 1)]
    p, q = pade(taylor, n, n)  # numerator and denominator in x = s tau
    num = p.coeffs * tau ** np.arange(n, -1, -1)  # in s, highest power first
    den = q.coeffs * tau ** np.arange(n, -1, -1)
    return tf2ss(num, den)


def delayed_loop(v, tau, n, law):
    """[plant 8; per-sensor filters; law states]: law = (A, B, C, D) or a gain row (D only)."""
    A8 = closed_loop(v, [0.0] * 6, "second_order")
    Cd, Cv, Ca = sensor_rows(v)
    yrow = np.hstack([Cd, Cv, np.zeros((6, 2))]) + Ca @ A8[3:6, :]
    af, bf, cf, df = pade_filter(tau, n)
    ns = len(SENSORS)
    AF = np.kron(np.eye(ns), af)
    BF = np.kron(np.eye(ns), bf)
    CF = np.kron(np.eye(ns), cf)
    DF = df[0, 0] * np.eye(ns)
    ac, bc, cc, dc = law if isinstance(law, tuple) else (np.zeros((0, 0)), np.zeros((0, ns)), np.zeros((1, 0)), np.array([law]))
    nf, nc = AF.shape[0], ac.shape[0]
    N = 8 + nf + nc
    # y_d over the states [plant, filters, law].
    yd = np.hstack([DF @ yrow, CF, np.zeros((ns, nc))])
    A = np.zeros((N, N))
    A[:8, :8] = A8
    A[8:8 + nf, :8] = BF @ yrow
    A[8:8 + nf, 8:8 + nf] = AF
    A[8 + nf:, :] = bc @ yd
    A[8 + nf:, 8 + nf:] += ac
    u = -(dc @ yd)[0] / DEG  # the command [rad] over the states
    u[8 + nf:] -= cc[0] / DEG
    A[7, :] += W * W * u
    return A, nf + nc


with tempfile.TemporaryDirectory() as tmp:
    base = (ROOT / "scenarios" / "case1_x045.toml").read_text()
    surface = ("\n[[control.surface]]\nname = \"canard\"\nkind = \"stabilizer\"\nunit = \"deg\"\n"
               f"actuator = {{ natural_frequency = {W}, damping = {Z} }}\n")
    cases = [
        ("gain, delay 0.01 s, order 2", 0.01, 2, GAIN,
         "\n[control.law]\nkind = \"gain\"\nsensors = " + json.dumps(SENSORS) + "\ngain = [" + json.dumps(GAIN) + "]\n"),
        ("state space, delay 0.005 s, order 3", 0.005, 3, (AC, BC, CC, DC),
         "\n[control.law]\nkind = \"state_space\"\nsensors = " + json.dumps(SENSORS)
         + f"\nA = {mat(AC)}\nB = {mat(BC)}\nC = {mat(CC)}\nD = {mat(DC)}\n"),
    ]
    for i, (what, tau, n, law, text) in enumerate(cases):
        path = Path(tmp) / f"delay{i}.toml"
        path.write_text(base + surface + text + f"delay = {tau}\ndelay_order = {n}\n")
        for ratio in (0.5, 0.86, 1.1):
            A, extra = delayed_loop(ratio * v_dc, tau, n, law)
            ev = np.linalg.eigvals(A)
            ff = flexfly_roots(path, ratio)
            scale = np.abs(ev).max()
            nz_ff = ff[np.abs(ff) > 1e-6 * scale]
            nz_ev = ev[np.abs(ev) > 1e-6 * scale]
            assert len(ff) == len(ev) + extra, (len(ff), len(ev), extra)
            assert len(nz_ff) == len(nz_ev), (len(nz_ff), len(nz_ev))
            d = max(np.abs(nz_ff - x).min() for x in nz_ev) / scale
            worst = max(worst, d)
            print(f"{what}: V = {ratio:4.2f} V_DC: {len(nz_ev)} non-zero roots, {len(ff) - len(nz_ff)} at 0, max |flexfly - numpy| / max|root| = {d:.1e}")


# A first-order actuator (actuator = { time_constant = T }): numpy's states [xi, xi', delta]
# with T delta' = u_c - delta, u_c = -g y and y = yrow x + Ca m delta (the load factor reads
# xi'', which delta moves). flexfly folds delta into the law as the velocity of a neutral
# coordinate: one more root at s = 0.
TF = 0.015


def first_order_loop(v, gain):
    A8 = closed_loop(v, [0.0] * 6, "second_order")
    Cd, Cv, Ca = sensor_rows(v)
    g = np.array(gain) / DEG
    A = np.zeros((7, 7))
    A[:6, :7] = A8[:6, :7]  # xi' and xi'' = a x + m delta (no actuator rate in them)
    yrow = np.hstack([Cd, Cv, np.zeros((6, 1))]) + Ca @ A[3:6, :]
    A[6, :] = -(g @ yrow) / TF
    A[6, 6] -= 1.0 / TF
    return A


with tempfile.TemporaryDirectory() as tmp:
    path = scenario(tmp, GAIN, "second_order")
    path.write_text(path.read_text().replace(f"actuator = {{ natural_frequency = {W}, damping = {Z} }}",
                                             f"actuator = {{ time_constant = {TF} }}"))
    for ratio in (0.5, 0.86, 1.1):
        ev = np.linalg.eigvals(first_order_loop(ratio * v_dc, GAIN))
        ff = flexfly_roots(path, ratio)
        scale = np.abs(ev).max()
        nz_ff = ff[np.abs(ff) > 1e-6 * scale]
        nz_ev = ev[np.abs(ev) > 1e-6 * scale]
        assert len(ff) == len(ev) + 1, (len(ff), len(ev))
        assert len(nz_ff) == len(nz_ev), (nz_ff, nz_ev)
        d = max(np.abs(nz_ff - x).min() for x in nz_ev) / scale
        worst = max(worst, d)
        print(f"first order  V = {ratio:4.2f} V_DC: {len(nz_ev)} non-zero roots, {len(ff) - len(nz_ff)} at 0 (numpy {len(ev) - len(nz_ev)}), max |flexfly - numpy| / max|root| = {d:.1e}")

assert worst < 1e-9, worst
print(f"closed-loop eigenvalues agree with the numpy assembly to {worst:.1e}")

# The saturating loop in the time domain: the bundled law with a 2 deg position limit on the
# command, released with 0.5 deg of pitch at 0.9536 V_DC (it saturates, and the flutter the
# loop held off grows). scipy integrates numpy's loop with the clamp on the actuator's input,
# x' = A0 x + b clip(u_c), against flexfly's dopri5 run.
from scipy.integrate import solve_ivp  # noqa: E402

LAW4 = [0.0, 0.2, 5.6, 0.08, 0.0, 0.0]
LIMIT = math.radians(2.0)
v = 0.9536 * v_dc
A0 = closed_loop(v, [0.0] * 6, "second_order")
crow = (closed_loop(v, LAW4, "second_order")[7] - A0[7]) / (W * W)


def rhs(t, x):
    dx = A0 @ x
    dx[7] += W * W * np.clip(crow @ x, -LIMIT, LIMIT)
    return dx


x0 = np.zeros(8)
x0[2] = math.radians(0.5)
t_out = np.linspace(0.0, 1.5, 1501)
ref = solve_ivp(rhs, (0.0, 1.5), x0, method="DOP853", rtol=1e-11, atol=1e-14, t_eval=t_out, max_step=2e-4)
with tempfile.TemporaryDirectory() as tmp:
    csv_path = Path(tmp) / "sat.csv"
    run = subprocess.run([exe, "simulate", str(ROOT / "scenarios" / "control" / "case1_canard.toml"), "-q", "--json", "--csv", str(csv_path),
                          "--set", "control.surface.0.position_limit=2.0", "--set", "simulation.duration=1.5"],
                         check=True, capture_output=True, text=True)
    reported = json.loads(run.stdout)["saturation"][0]
    data = np.genfromtxt(csv_path, delimiter=",", names=True)
sat_worst = 0.0
for col, row in (("pitch_deg", np.degrees(ref.y[2])), ("canard_deg", np.degrees(ref.y[6]))):
    # flexfly stops the run at the paper aircraft's amplitude limit: compare what it kept.
    k = len(data[col])
    assert k > 500, k
    d = np.abs(data[col] - row[:k]).max() / np.abs(row[:k]).max()
    sat_worst = max(sat_worst, d)
    print(f"saturating loop, {col}: max |flexfly - scipy| / max|scipy| = {d:.1e} to t = {t_out[k - 1]:.3f} s (peak {np.abs(row[:k]).max():.4f})")
saturated = np.mean(np.abs(np.degrees(crow @ ref.y[:, :k])) > 2.0)
print(f"the command is past its limit {100 * saturated:.0f} % of the time")
assert saturated > 0.1, saturated
assert sat_worst < 1e-6, sat_worst
print(f"flexfly reports the canard command past its limit in {reported['percent_of_samples']:.2f} % of the samples, scipy {100 * saturated:.2f} %")
assert abs(reported["percent_of_samples"] - 100 * saturated) < 0.5, (reported, saturated)

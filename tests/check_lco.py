"""A limit cycle against its describing-function estimate: the lag-state typical section with a
flap (tests/check_control.py's model file), a second-order actuator, and a pitch-rate law
whose gain is 1.5 times the gain that destabilizes the loop, with a 1 deg position limit on the
command. Linear, the loop is unstable; the limit holds the oscillation at the amplitude where
the saturation's describing function brings the gain back to critical:

    N(A) = (2/pi) (asin(a/A) + (a/A) sqrt(1 - (a/A)^2)) = g_crit / g,   a = 1 deg

g_crit and the crossing frequency come from numpy's eigenvalues of the closed loop
(check_control.py's independent assembly), bisected on the gain. flexfly's `simulate` must
report a limit cycle with the command's amplitude within 10 % of A and its frequency within
10 % of the crossing's.

usage: python tests/check_lco.py FLEXFLY_EXE
"""
import json
import math
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
exe = sys.argv[1]
# check_control.py's definitions (it runs its own checks on the way).
ns = {"__file__": str(ROOT / "tests" / "check_control.py"), "__name__": "check_control"}
exec(compile((ROOT / "tests" / "check_control.py").read_text(), "check_control.py", "exec"), ns)
file_loop, FLAP, MODEL, WF, ZF = ns["file_loop"], ns["FLAP"], ns["MODEL"], ns["WF"], ns["ZF"]
RHO, V = 1.225, 25.0
NAMES = ["pitch_deg", "plunge_mm", "pitch_rate"]


def rightmost(g):
    """The rightmost oscillatory root of the loop u = -g pitch_rate [deg per rad/s]."""
    ns["LAW"] = (NAMES, [0.0, 0.0, g])
    ev = np.linalg.eigvals(file_loop(V, RHO))
    osc = ev[np.abs(ev.imag) > 1e-6]
    return osc[np.argmax(osc.real)]


# Positive feedback of pitch rate (g < 0) destabilizes the loop past g_crit.
lo, hi = -1.0, -100.0
assert rightmost(lo).real < 0 < rightmost(hi).real
for _ in range(200):
    mid = 0.5 * (lo + hi)
    if rightmost(mid).real < 0:
        lo = mid
    else:
        hi = mid
g_crit = 0.5 * (lo + hi)
omega_crit = abs(rightmost(g_crit).imag)
g = 1.5 * g_crit


def describing(r):
    """N for the saturation at amplitude ratio A / a = 1 / r (r <= 1)."""
    return 2 / math.pi * (math.asin(r) + r * math.sqrt(1 - r * r))


lo_r, hi_r = 1e-9, 1.0
target = g_crit / g
for _ in range(200):
    mid = 0.5 * (lo_r + hi_r)
    if describing(mid) < target:
        lo_r = mid
    else:
        hi_r = mid
amplitude = 1.0 / (0.5 * (lo_r + hi_r))  # [deg], a = 1 deg
print(f"numpy: g_crit = {g_crit:.6f} deg per rad/s at {omega_crit:.3f} rad/s; g = 1.5 g_crit; describing function: A = {amplitude:.4f} deg")

with tempfile.TemporaryDirectory() as tmp:
    t = Path(tmp)
    ctl = "\n[[control]]\nname = \"flap\"\nunit = \"rad\"\n" + "".join(
        f"{k} = {json.dumps(FLAP[k])}\n" for k in ("B0", "B1", "B2", "lag"))
    (t / "models").mkdir()
    (t / "models" / "lag_section.toml").write_text(MODEL.read_text().replace("\n[geometry]", ctl + "\n[geometry]"))
    scen = (ROOT / "scenarios" / "lag_section.toml").read_text() + (
        "\n[[control.surface]]\nname = \"flap\"\nkind = \"flap\"\nunit = \"deg\"\n"
        f"actuator = {{ natural_frequency = {WF}, damping = {ZF} }}\nposition_limit = 1.0\n"
        "\n[control.law]\nkind = \"gain\"\nsensors = " + json.dumps(NAMES) + f"\ngain = [[0.0, 0.0, {g!r}]]\n")
    (t / "lco.toml").write_text(scen)
    out = subprocess.run([exe, "simulate", str(t / "lco.toml"), "-q", "--json", "--set", "simulation.duration=10",
                          "--set", "initial.pitch=0.001"], check=True, capture_output=True, text=True).stdout
d = json.loads(out)["detection"]
amps = dict(d.get("amplitudes", []))
print(f"flexfly: {d['verdict']}, omega = {d['frequency']:.3f} rad/s, flap_command amplitude {amps.get('flap_command')} deg")
assert d["verdict"] == "limit_cycle", d
assert abs(amps["flap_command"] - amplitude) <= 0.1 * amplitude, (amps["flap_command"], amplitude)
assert abs(d["frequency"] - omega_crit) <= 0.1 * omega_crit, (d["frequency"], omega_crit)
print(f"limit cycle: amplitude {100 * (amps['flap_command'] / amplitude - 1):+.2f} % and frequency {100 * (d['frequency'] / omega_crit - 1):+.2f} % against the describing function")

"""Independent check of `flexfly margins`: python-control's stability_margins on the return ratio
that numpy assembles (tests/check_control.py's closed loop with the canard loop broken at the
actuator input) against flexfly's gain and phase crossings, at several speeds.

L(s) = c (sI - A)^-1 b with A the loop at zero gain, b the actuator input (omega^2 on the
actuator's acceleration row) and c the command row k G (sensor rows): closing u = -r gives the
closed loop of tests/check_control.py.

usage: python tests/check_margins.py FLEXFLY_EXE
"""
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import control
import numpy as np

import control_model

exe = sys.argv[1]
# check_control.py's model and loop, without running its checks.
ns = control_model.load(exe)
closed_loop, scenario, v_dc, W, GAIN = ns["closed_loop"], ns["scenario"], ns["v_dc"], ns["W"], ns["GAIN"]
# The bundled suppression law (scenarios/control/) and check_control.py's law on six sensors
# (an acceleration among them).
LAWS = ([0.0, 0.2, 5.6, 0.08, 0.0, 0.0], GAIN)


def return_ratio(ratio, gain):
    v = ratio * v_dc
    a = closed_loop(v, [0.0] * 6, "second_order")
    acl = closed_loop(v, gain, "second_order")
    crow = (acl[7] - a[7]) / (W * W)  # the actuator row gains W^2 u_c, u_c = crow x
    b = np.zeros((8, 1))
    b[7, 0] = W * W
    return control.ss(a, b, -crow.reshape(1, 8), np.zeros((1, 1)))


RATIOS = (0.3, 0.6, 0.8, 0.86, 0.95, 1.25)
worst_w = worst_gm = worst_pm = 0.0
worst_disk_value = worst_disk_grid = worst_response = 0.0
disks = 0
for law in LAWS:
  with tempfile.TemporaryDirectory() as tmp:
    path = scenario(tmp, law, "second_order")
    for ratio in RATIOS:
        csv_path = Path(tmp) / "response.csv"
        out = subprocess.run(
            [exe, "margins", str(path), "--from", repr(ratio), "--to", repr(ratio * 1.0000001), "--steps", "2", "--json",
             "--response", str(csv_path)],
            check=True, capture_output=True, text=True,
        ).stdout
        p = json.loads(out)["points"][0]
        sys_l = return_ratio(ratio, law)
        # The response table: L(j omega) at its frequencies against numpy's, and its dB and
        # degree columns against L itself.
        rows = np.genfromtxt(csv_path, delimiter=",", skip_header=1, usecols=range(1, 8))
        rows = rows[np.isclose(rows[:, 1], ratio, rtol=1e-12)]
        lw = np.array([complex(np.squeeze(sys_l(1j * w))) for w in rows[::97, 2]])
        ours = rows[::97, 3] + 1j * rows[::97, 4]
        worst_response = max(worst_response, float(np.max(np.abs(ours - lw) / np.abs(lw))))
        assert np.allclose(rows[:, 5], 20 * np.log10(np.abs(rows[:, 3] + 1j * rows[:, 4])), rtol=0, atol=1e-9)
        assert np.allclose(rows[:, 6], np.degrees(np.angle(rows[:, 3] + 1j * rows[:, 4])), rtol=0, atol=1e-9)
        # The disk margin (skew 0) of a stable closed loop: python-control's disk_margins on a
        # dense grid is a minimum over its grid, so at least flexfly's refined margin and within
        # the grid's resolution of it; numpy's |S - T|/2 at flexfly's peak is 1/a.
        stable = bool(np.all(np.linalg.eigvals(closed_loop(ratio * v_dc, law, "second_order")).real <= 1e-9))
        assert p["closed_loop_stable"] == stable, (ratio, p["closed_loop_stable"], stable)
        assert (p["disk"] is not None) == stable, (ratio, p["disk"])
        if stable:
            d = p["disk"]
            ev = np.abs(np.linalg.eigvals(sys_l.A))
            grid = np.logspace(np.log10(1e-3 * ev[ev > 1e-6 * ev.max()].min()), np.log10(100 * ev.max()), 40001)
            dm, dgm, dpm = control.disk_margins(sys_l, grid, skew=0.0)
            l = complex(np.squeeze(sys_l(1j * d["omega"])))
            worst_disk_value = max(worst_disk_value, abs(abs((1 - l) / (2 * (1 + l))) * d["alpha"] - 1))
            assert d["alpha"] <= dm * (1 + 1e-9), (ratio, d["alpha"], dm)
            worst_disk_grid = max(worst_disk_grid, (dm - d["alpha"]) / dm)
            assert abs(d["phase_margin_deg"] - np.degrees(2 * np.arctan(d["alpha"] / 2))) < 1e-9
            if dm < 2:
                assert abs(d["gain_margin_db"] - 20 * np.log10((1 + d["alpha"] / 2) / (1 - d["alpha"] / 2))) < 1e-9
            disks += 1
            print(f"{'':15s} disk margin: python-control {dm:.6f} ({dgm:.3f} dB, {dpm:.3f} deg), flexfly {d['alpha']:.6f} at {d['omega']:.3f} rad/s")
        gm, pm, _, wpc, wgc, _ = control.stability_margins(sys_l, returnall=True)
        # flexfly searches up to 100 times the largest root; python-control's polynomial route
        # also reports round-off crossings far above it (|L| ~ 1e-29 at 1e9 rad/s).
        top = 100 * np.abs(np.linalg.eigvals(sys_l.A)).max()
        # python-control leaves out omega = 0 (its epsw): compare the crossings above it.
        ours_g = [(c["omega"], c["margin"]) for c in p["gain_crossings"] if c["omega"] > 0]
        ours_p = [(c["omega"], c["margin"]) for c in p["phase_crossings"]]
        theirs_g = [(w, 20 * np.log10(g)) for g, w in zip(np.atleast_1d(gm), np.atleast_1d(wpc)) if np.isfinite(g) and 1e-2 < w < top]
        theirs_p = [(w, m) for m, w in zip(np.atleast_1d(pm), np.atleast_1d(wgc)) if np.isfinite(m) and 1e-2 < w < top]
        print(f"V = {ratio:.2f} V_DC: python-control GM {[(round(w, 3), round(g, 3)) for w, g in theirs_g]} PM {[(round(w, 3), round(m, 3)) for w, m in theirs_p]}")
        print(f"{'':15s} flexfly        GM {[(round(w, 3), round(g, 3)) for w, g in ours_g]} PM {[(round(w, 3), round(m, 3)) for w, m in ours_p]}")
        assert len(ours_g) == len(theirs_g) and len(ours_p) == len(theirs_p), (ratio, ours_g, theirs_g, ours_p, theirs_p)
        # The static crossing (omega = 0), against numpy's L at omega -> 0.
        l0 = complex(np.squeeze(sys_l(1e-9j)))
        static = [c["margin"] for c in p["gain_crossings"] if c["omega"] == 0]
        if l0 is not None and l0.real < 0 and abs(l0.imag) < 1e-3 * abs(l0.real):
            assert len(static) == 1, (ratio, static, l0)
            worst_gm = max(worst_gm, abs(static[0] - 20 * np.log10(-1 / l0.real)))
            print(f"{'':15s} static gain margin: numpy {20 * np.log10(-1 / l0.real):.6f} dB, flexfly {static[0]:.6f} dB")
        else:
            assert not static, (ratio, static, l0)
        for (w1, g1), (w2, g2) in zip(sorted(ours_g), sorted(theirs_g)):
            worst_w = max(worst_w, abs(w1 - w2) / w2)
            worst_gm = max(worst_gm, abs(g1 - g2))
        for (w1, m1), (w2, m2) in zip(sorted(ours_p), sorted(theirs_p)):
            worst_w = max(worst_w, abs(w1 - w2) / w2)
            # python-control's phase margin is 180 + phase in (-180, 180] too, up to a turn.
            worst_pm = max(worst_pm, abs((m1 - m2 + 180) % 360 - 180))
print(f"margins agree with python-control: crossover frequencies to {worst_w:.1e} relative, gain margins to {worst_gm:.1e} dB, phase margins to {worst_pm:.1e} deg")
assert worst_w < 1e-6 and worst_gm < 1e-6 and worst_pm < 1e-5, (worst_w, worst_gm, worst_pm)
print(f"margins --response: L(j omega) agrees with numpy's return ratio to {worst_response:.1e} relative")
# The two assemblies of A agree to rounding; near the lightly damped resonances L amplifies that
# (3e-9 observed), hence 1e-7, not 1e-12.
assert worst_response < 1e-7, worst_response
print(f"disk margins of {disks} stable loops: |S - T|/2 at flexfly's peak is 1/a to {worst_disk_value:.1e}; python-control's grid minimum is at most {worst_disk_grid:.1e} above flexfly's refined one")
# The grid has 40001 points over about seven decades: its minimum is within ~1e-6 of the peak.
assert disks >= 8 and worst_disk_value < 1e-9 and worst_disk_grid < 1e-5, (disks, worst_disk_value, worst_disk_grid)

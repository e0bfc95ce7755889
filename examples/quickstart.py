# %% [markdown]
# # flexfly from Python
# Case 1 of Weisshaar & Zeiler (1983): its flutter speed, a simulated flight near it, your own
# model from NumPy arrays, and a cross-check with python-control. Run it as a script or cell by
# cell (`# %%`) in VS Code or Jupyter. Needs `pip install ./python matplotlib control`.

# %%
import os
from pathlib import Path

import numpy as np

import flexfly

ROOT = Path(__file__).resolve().parents[1] if "__file__" in globals() else Path.cwd()
OUT = Path(os.environ.get("FLEXFLY_EXAMPLE_OUT", "."))

# %% Stability of the paper aircraft: body-freedom flutter as a fraction of V_DC
sc = flexfly.Scenario.load(ROOT / "scenarios" / "case1_x045.toml")
st = flexfly.stability(sc)
onset = next(f for f in st["flutter"] if f["onset"])
print(f"{sc.name}: flutter at {onset['speed_ratio']:.4f} V_DC, {onset['frequency']:.2f} rad/s")

# %% A flight at 0.95 V_F from the scenario's disturbance: stable, the BFF mode still decays
near = sc.set("flight.speed_ratio", 0.95 * onset["speed_ratio"]).set("simulation.duration", 4.0)
run = flexfly.simulate(near)
print("detection:", run.report["detection"]["verdict"], run.report["detection"]["growth_rate"])

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

fig, ax = plt.subplots(2, 1, sharex=True, figsize=(7, 5))
ax[0].plot(run.time, run.channels["pitch"])
ax[0].set_ylabel(f"pitch [{run.units['pitch']}]")
ax[1].plot(run.time, run.channels["tip_deflection"], color="tab:red")
ax[1].set_ylabel(f"tip deflection [{run.units['tip_deflection']}]")
ax[1].set_xlabel("t [s]")
fig.savefig(OUT / "quickstart_run.png", dpi=100)

# %% Your own model from NumPy arrays: a pitch-plunge typical section (b = 0.5 m,
# Hodges & Pierce parameters) in the Roger form of docs/model-files.md, at 80 % of b omega_theta
pi = np.pi
section = flexfly.Model.from_arrays(
    mass=np.array([[19.242255003237485, 0.9621127501618743], [0.9621127501618743, 1.154535300194249]]),
    stiffness=np.diag([7696.902001294994, 2886.3382504856227]),
    A0=np.array([[0.0, -2 * pi], [0.0, 0.3 * pi]]),
    A1=np.array([[-4 * pi, -1.4 * pi], [0.6 * pi, -0.14 * pi]]),
    G0=np.array([-2 * pi, 0.3 * pi]),
    reference_length=0.5,
    reference_speed=25.0,
    dofs=["plunge", "pitch"],
    units="si",
)
own = flexfly.Scenario.from_model(
    section, density=1.225, speed_ratio=0.8, extra="[initial]\npitch = 0.02\n"
)
print("own model: flutter at", [round(f["speed"], 3) for f in flexfly.stability(own)["flutter"]], "m/s")
m = flexfly.modes(own)
for s, label in zip(m.eigenvalues, m.labels):
    if s.imag > 0:
        print(f"{label:8s} s = {s.real:+.4f} {s.imag:+.4f}i 1/s")

# %% Cross-check with python-control: the same state space, the same roots
import control

A, B, C, D = flexfly.state_space(own)
poles = control.poles(control.ss(A, B, C, D))
worst = max(np.min(np.abs(poles - s)) / max(abs(s), 1.0) for s in m.eigenvalues)
print(f"python-control poles vs flexfly roots: worst relative difference {worst:.1e}")
assert worst < 1e-9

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

# %% Your own model: a pitch-plunge typical section as a model file (the format of
# docs/model-files.md), flown at 80 % of its flutter speed
model = ROOT / "scenarios" / "models" / "typical_section.toml"
own = flexfly.Scenario.from_toml(
    f'[model]\nfile = "{model}"\n[flight]\nspeed_ratio = 0.8\ndensity = 1.225\n'
    "[initial]\npitch = 0.02\n[simulation]\nduration = 2.0\n",
    path=ROOT / "scenarios" / "own.toml",
)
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

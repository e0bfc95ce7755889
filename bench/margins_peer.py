"""The peer of `flexfly margins scenarios/control/case1_canard.toml` (21 speeds, 0.1 .. 1.2 of
the open loop's flutter onset): python-control's stability_margins on numpy's return ratio of
the same loop (tests/check_control.py's assembly) at the same speeds.

    python bench/margins_peer.py          # prints one line per speed
"""
import sys
from pathlib import Path

import control
import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))
import control_model  # noqa: E402

ns = control_model.load("flexfly")
closed_loop, v_dc, W = ns["closed_loop"], ns["v_dc"], ns["W"]
LAW = [0.0, 0.2, 5.6, 0.08, 0.0, 0.0]
V_F = 0.8668654947310841  # the open loop's flutter onset, V / V_DC
for r in np.linspace(0.1, 1.2 * V_F, 21):
    a = closed_loop(r * v_dc, [0.0] * 6, "second_order")
    crow = (closed_loop(r * v_dc, LAW, "second_order")[7] - a[7]) / (W * W)
    b = np.zeros((8, 1))
    b[7, 0] = W * W
    gm, pm, _, wpc, wgc, _ = control.stability_margins(control.ss(a, b, -crow.reshape(1, 8), np.zeros((1, 1))), returnall=True)
    print(f"{r:.4f} {np.atleast_1d(gm)} {np.atleast_1d(pm)}")

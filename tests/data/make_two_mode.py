#!/usr/bin/env python3
"""Writes tests/data/two_mode.csv: a record flexfly did not make. Two damped modes with known
poles (omega 12.0 rad/s, zeta 0.04; omega 47.0 rad/s, zeta 0.12) seen by three sensors, plus 1%
Gaussian noise (relative to each channel's RMS), sampled at 500 Hz for 6 s. numpy only."""
import numpy as np

rng = np.random.default_rng(20261215)
dt, n = 0.002, 3000
t = np.arange(n) * dt
modes = [(12.0, 0.04), (47.0, 0.12)]
shapes = [np.array([1.0, 0.6, -0.3]), np.array([0.2, -0.5, 1.0])]
phases = [0.3, 1.1]
y = np.zeros((n, 3))
for (w, z), phi, ph in zip(modes, shapes, phases):
    s = -z * w + 1j * w * np.sqrt(1 - z * z)
    y += np.outer(np.real(np.exp(s * t + 1j * ph)), phi)
y += 0.01 * y.std(axis=0) * rng.standard_normal(y.shape)
with open(__file__.replace("make_two_mode.py", "two_mode.csv"), "w") as f:
    f.write("time,acc_a,acc_b,acc_c\n")
    for k in range(n):
        f.write(f"{t[k]:.6f},{y[k, 0]:.9e},{y[k, 1]:.9e},{y[k, 2]:.9e}\n")

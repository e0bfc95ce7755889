#!/usr/bin/env python3
"""The Cramer-Rao floor of one mode, checked by simulation: the least-squares (maximum
likelihood) estimate of x' = A x + w from the full, noise-free state of a single mode
(case 1 body-freedom mode at 0.8 V_F: omega_d 12.579 rad/s, zeta 0.1916), 200 records of
120 s. Prints the scatter against sqrt(zeta/(omega T)) and 1/sqrt(zeta omega T) and the share
of records within 1% in frequency and 15% in damping ratio (README, NExT-ERA)."""
import numpy as np
from scipy.linalg import expm, solve_continuous_lyapunov as lyap
w, z, T, dt = 12.579/np.sqrt(1-0.1916**2), 0.1916, 120.0, 0.01
A = np.array([[0,1],[-w*w,-2*z*w]]); Q = np.array([[0,0],[0,1.0]])
Phi = expm(A*dt)
P = lyap(A, -Q); Qd = P - Phi@P@Phi.T
L = np.linalg.cholesky(Qd)
n = int(T/dt); rng = np.random.default_rng(0)
ws=[]; zs=[]
for s in range(200):
    e = rng.standard_normal((n,2))@L.T
    x = np.zeros((n,2)); x[0] = np.linalg.cholesky(P)@rng.standard_normal(2)
    for k in range(n-1): x[k+1] = Phi@x[k] + e[k]
    X0, X1 = x[:-1], x[1:]
    Ph = np.linalg.solve(X0.T@X0, X0.T@X1).T
    s_ = np.log(np.linalg.eigvals(Ph).astype(complex))/dt
    s_ = s_[np.argmax(s_.imag)]
    ws.append(s_.imag); zs.append(-s_.real/abs(s_))
ws=np.array(ws); zs=np.array(zs)
wd = w*np.sqrt(1-z*z)
print("omega_d rel std %.4f  mean bias %.4f; zeta rel std %.4f; frac |dw|<1%%: %.2f, frac |dz|<15%%: %.2f" % (ws.std()/wd, ws.mean()/wd-1, zs.std()/z, np.mean(abs(ws/wd-1)<0.01), np.mean(abs(zs/z-1)<0.15)))
print("theory sqrt(z/(wT)) = %.4f, 1/sqrt(zwT) = %.4f" % (np.sqrt(z/(w*T)), 1/np.sqrt(z*w*T)))

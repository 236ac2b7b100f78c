#!/usr/bin/env python3
"""independent_damping.py - lesson 13's numbers (classical damping) from an
independent computation: the lesson's M, K and C matrices as the tool gives
them (`torsolab lesson 13 --eval 'M(S2,L3)'` ...), then, with numpy only,
the undamped modes from eig(M^-1 K) (not LAPACK dsygv), the modal damping
matrix Phi^T C Phi, kappa and epsilon of the lesson, the damped modes from
the first-order form z' = [0 I; -M^-1 K -M^-1 C] z (numpy's eig, not
dgeev through torsolab), their modal phase collinearity (Pappa, Elliott and
Schenk 1993), and Rayleigh's alpha and beta through Kitazaki's modes 1 and
4 by solving the 2x2 system with numpy (not the lesson's closed form).

Usage: independent_damping.py TORSOLAB LESSON (lessons/13-classical-damping.txt)
Exit 0 when every number agrees with the lesson's --eval to 1e-6 relative.
"""
import subprocess
import sys

import numpy as np

TORSOLAB, LESSON = sys.argv[1], sys.argv[2]
JOINTS = ["S2", "L3", "T11", "T6", "T1"]


def ev(expr):
    out = subprocess.run([TORSOLAB, "lesson", LESSON, "--eval", expr], check=True,
                         capture_output=True, text=True).stdout
    return float(out)


def matrix(name):
    return np.array([[ev("%s(%s,%s)" % (name, a, b)) for b in JOINTS] for a in JOINTS])


M, K, C = matrix("M"), matrix("K"), matrix("C")
n = len(JOINTS)

# undamped: M^-1 K phi = w^2 phi, ascending, phi^T M phi = 1
w2, phi = np.linalg.eig(np.linalg.solve(M, K))
order = np.argsort(w2.real)
w2 = w2.real[order]
phi = phi.real[:, order]
for r in range(n):
    phi[:, r] /= np.sqrt(phi[:, r] @ M @ phi[:, r])
Ct = phi.T @ C @ phi

# damped: the oscillatory roots in ascending |lambda|
A = np.block([[np.zeros((n, n)), np.eye(n)],
              [-np.linalg.solve(M, K), -np.linalg.solve(M, C)]])
lam, V = np.linalg.eig(A)
osc = sorted([i for i in range(2 * n) if lam[i].imag > 0], key=lambda i: abs(lam[i]))


def mpc(x):
    u, v = x.real, x.imag
    sxx, syy, sxy = u @ u, v @ v, u @ v
    return ((sxx - syy) ** 2 + 4 * sxy ** 2) / (sxx + syy) ** 2


bad = 0


def check(what, mine, expr):
    global bad
    tool = ev(expr)
    ok = abs(mine - tool) <= 1e-6 * max(abs(mine), 1e-12)
    print("%-4s %-26s independent %.9g  lesson %.9g" % ("ok" if ok else "FAIL", what, mine, tool))
    bad += not ok


# the partners of Kitazaki's first two modes: every root oscillates here
p1, p2 = int(ev("p1")) - 1, int(ev("p2")) - 1
if len(osc) != n:
    print("FAIL: %d oscillatory roots, %d degrees of freedom" % (len(osc), n))
    sys.exit(1)
check("kappa12", abs(Ct[p1, p2]) / np.sqrt(Ct[p1, p1] * Ct[p2, p2]), "kappa12")
check("eps12", np.sqrt(w2[p1]) * abs(Ct[p1, p2]) / abs(w2[p2] - w2[p1]), "eps12")
for k in range(4):
    i = osc[int(ev("paired(%d)" % (k + 1))) - 1]
    check("mpc of partner %d" % (k + 1), mpc(V[:n, i]), "mpc(paired(%d))" % (k + 1))
    check("zeta of partner %d" % (k + 1), -lam[i].real / abs(lam[i]), "zeta(paired(%d))" % (k + 1))

# Rayleigh through targets 1 and 4: alpha/(2w) + beta w/2 = zeta
w = [2 * np.pi * ev("target_f(%d)" % k) for k in (1, 2, 3, 4)]
z = [ev("target_zeta(%d)" % k) for k in (1, 2, 3, 4)]
alpha, beta = np.linalg.solve([[1 / (2 * w[0]), w[0] / 2], [1 / (2 * w[3]), w[3] / 2]],
                              [z[0], z[3]])
check("alpha (modes 1, 4)", alpha, "alpha_R")
check("beta (modes 1, 4)", beta, "beta_R")
check("Rayleigh zeta of mode 2", alpha / (2 * w[1]) + beta * w[1] / 2, "zR2")
check("Rayleigh zeta of mode 3", alpha / (2 * w[2]) + beta * w[2] / 2, "zR3")
sys.exit(1 if bad else 0)

#!/usr/bin/env python3
"""Writes the exact reference values of the validation studies (trust grade A: closed forms
and the published equations solved here, independently of the engine). Pure Python, no
dependencies: python3 studies/validation/reference/generate.py (from the repository root)
rewrites the CSV files beside this script. The formulas are cited in each file's header."""
import cmath
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def write(name, header, comment, rows):
    with open(os.path.join(HERE, name), "w") as f:
        for line in comment.strip().splitlines():
            f.write("# " + line + "\n")
        f.write(",".join(header) + "\n")
        for r in rows:
            f.write(",".join(x if isinstance(x, str) else repr(float(x)) for x in r) + "\n")


# 1. Hover flap exponents of the centrally hinged rigid blade (REFERENCE.md section 2, A):
#    s = -gamma/16 +- i sqrt(p^2 - (gamma/16)^2).
rows = []
for p in (1.0, 1.15):
    for gamma in (2.0, 4.0, 6.0, 8.0, 10.0, 12.0):
        s = -gamma / 16.0
        rows.append((repr(p), gamma, s, math.sqrt(p * p - s * s)))
write("hover_flap_exponents.csv", ["p", "gamma", "sigma", "frequency"],
      """Hover flap exponents of a centrally hinged rigid blade, linear aerodynamics (REFERENCE.md
section 2, trust A): sigma = -gamma/16, frequency = sqrt(p^2 - (gamma/16)^2) per rev.""", rows)

# 2. Floquet determinant of the forward-flight flap equation (REFERENCE.md section 2, A):
#    det Phi = exp(-gamma pi / 4) for every mu (Liouville).
gamma = 6.0
rows = [(mu, math.exp(-gamma * math.pi / 4.0)) for mu in (0.0, 0.2, 0.4, 0.6, 0.8, 1.0, 1.2, 1.4, 1.6)]
write("flap_floquet_determinant.csv", ["mu", "determinant"],
      """Determinant of the flap equation's Floquet transition matrix over one rev, gamma = 6:
exp(-gamma pi / 4) for every advance ratio (Liouville's formula; REFERENCE.md section 2, A).""", rows)


# 3. Glauert's momentum inflow, no shaft tilt: lambda_i = CT / (2 sqrt(mu^2 + lambda_i^2))
#    (Johnson, Helicopter Theory, 1980, section 4.1), by bisection.
def glauert(CT, mu):
    lo, hi = 0.0, 1.0
    for _ in range(200):
        li = 0.5 * (lo + hi)
        if 2.0 * li * math.hypot(mu, li) > CT:
            hi = li
        else:
            lo = li
    return 0.5 * (lo + hi)


CT = 0.005
rows = [(mu, glauert(CT, mu)) for mu in (0.0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4)]
write("glauert_inflow.csv", ["mu", "lambda_i"],
      """Glauert's momentum-theory induced inflow at CT = 0.005, shaft angle 0:
lambda_i = CT / (2 sqrt(mu^2 + lambda_i^2)) (Johnson, Helicopter Theory 1980, 4.1; A), bisection.""",
      rows)


# 4. Ormiston-Hodges hover flap-lag stability (REFERENCE.md section 10, A for the equations):
#    the perturbation equations about the equilibrium, written and linearized here as in
#    tests/physics/flap_lag_hover_test.cpp, their eigenvalues from the characteristic quartic
#    det(s^2 I - s C + S) = 0 (Durand-Kerner, polished by Newton).
def inv2(m):
    a, b, c, d = m[0][0], m[0][1], m[1][0], m[1][1]
    det = a * d - b * c
    return [[d / det, -b / det], [-c / det, a / det]]


def oh_stiffness(kb, kz, R, th):
    c, s = math.cos(th), math.sin(th)
    T = [[c, s], [-s, c]]
    Dinv = [[1.0 / kb, 0.0], [0.0, 1.0 / kz]]
    TtDT = [[sum(T[k][i] * Dinv[k][l] * T[l][j] for k in range(2) for l in range(2))
             for j in range(2)] for i in range(2)]
    C = [[(1 - R) * Dinv[i][j] + R * TtDT[i][j] for j in range(2)] for i in range(2)]
    return inv2(C)


def poly_roots(coef):  # coef[0] s^n + ... (monic after division)
    n = len(coef) - 1
    a = [c / coef[0] for c in coef]
    roots = [complex(0.4, 0.9) ** k for k in range(n)]
    ev = lambda z: sum(a[i] * z ** (n - i) for i in range(n + 1))
    for _ in range(2000):
        new = []
        for i, z in enumerate(roots):
            den = 1.0
            for j, w in enumerate(roots):
                if i != j:
                    den *= z - w
            new.append(z - ev(z) / den)
        roots = new
    der = lambda z: sum(a[i] * (n - i) * z ** (n - i - 1) for i in range(n))
    for _ in range(5):
        roots = [z - ev(z) / der(z) for z in roots]
    return roots


def oh_modes(gamma, pb, pz, R, theta_deg, lam, cd0, a=2 * math.pi):
    th = math.radians(theta_deg)
    K = oh_stiffness(pb * pb - 1.0, pz * pz, R, th)
    S = [[K[0][0] + 1.0, K[0][1]], [K[1][0], K[1][1]]]
    rhs = [gamma / 2 * (th / 4 - lam / 3), gamma / 2 * (lam * th / 3 - lam * lam / 2) + gamma * cd0 / (8 * a)]
    Si = inv2(S)
    b0 = Si[0][0] * rhs[0] + Si[0][1] * rhs[1]
    C = [[-gamma / 8, 2 * b0 + gamma / 2 * (-th / 2 + lam / 3)],
         [-2 * b0 + gamma / 2 * (th / 4 - 2 * lam / 3), -gamma / 2 * th * lam / 3 - gamma * cd0 / (4 * a)]]
    # det [[s^2 - C00 s + S00, -C01 s + S01], [-C10 s + S10, s^2 - C11 s + S11]]
    p1 = [1.0, -C[0][0], S[0][0]]
    p2 = [1.0, -C[1][1], S[1][1]]
    q1 = [-C[0][1], S[0][1]]
    q2 = [-C[1][0], S[1][0]]
    mul = lambda u, v: [sum(u[i] * v[k - i] for i in range(len(u)) if 0 <= k - i < len(v))
                        for k in range(len(u) + len(v) - 1)]
    A = mul(p1, p2)
    B = mul(q1, q2)
    quartic = [A[0], A[1], A[2] - B[0], A[3] - B[1], A[4] - B[2]]
    modes = []
    for s in poly_roots(quartic):
        if s.imag <= 0:
            continue
        # (s^2 - C00 s + S00) beta + (-C01 s + S01) zeta = 0: lag if |zeta| > |beta|.
        zb = -(s * s - C[0][0] * s + S[0][0]) / (-C[0][1] * s + S[0][1])
        modes.append(("lag" if abs(zb) > 1.0 else "flap", s))
    return modes


rows = []
for R in (0.0, 1.0):
    for theta in range(0, 21, 2):
        m = dict(oh_modes(5.0, 1.15, 1.15, R, float(theta), 0.0842, 0.01))
        if set(m) != {"lag", "flap"}:
            continue
        rows.append((repr(R), float(theta), m["lag"].real, m["lag"].imag, m["flap"].real, m["flap"].imag))
write("ormiston_hodges_flap_lag.csv",
      ["R", "theta_deg", "lag_sigma", "lag_frequency", "flap_sigma", "flap_frequency"],
      """Ormiston & Hodges (J. AHS 17(2), 1972) hover flap-lag stability of a hingeless blade:
gamma 5, p_beta = p_zeta = 1.15, lambda 0.0842 (held constant), cd0 0.01, a = 2 pi, springs
inboard (R = 0) or outboard (R = 1) of the pitch bearing. Their perturbation equations
(REFERENCE.md section 10, A for the equations) linearized about the equilibrium and solved
here (characteristic quartic); the mode whose eigenvector is mostly lag is "lag".""", rows)
print("wrote", sorted(f for f in os.listdir(HERE) if f.endswith(".csv")))


# 5. Hover blade-element momentum theory, small angles, twist, root cutout r0 and tip loss B
#    (Johnson, Helicopter Theory 1980, 2.4 and 2.6; Leishman 3.2), uniform momentum inflow
#    lambda = sqrt(CT / 2) over the whole disk, lift from r0 to B, drag from r0 to 1:
#    CT = (sigma a / 2) [theta0 (B^3 - r0^3) / 3 + theta_tw (B^4 - r0^4) / 4 - lambda (B^2 - r0^2) / 2]
#    CQ = CT lambda + sigma cd0 (1 - r0^4) / 8. Solved for theta0 at each target CT.
sigma, a, cd0, tw, r0, B = 0.08, 2 * math.pi, 0.011, math.radians(-10.0), 0.15, 0.97
rows = []
for k in range(1, 7):
    CT = 0.002 * k
    lam = math.sqrt(CT / 2.0)
    th0 = (2 * CT / (sigma * a) - tw * (B ** 4 - r0 ** 4) / 4 + lam * (B * B - r0 * r0) / 2) * 3 / (B ** 3 - r0 ** 3)
    CQ = CT * lam + sigma * cd0 * (1 - r0 ** 4) / 8
    rows.append((CT, math.degrees(th0), CQ, lam))
write("bemt_hover_small_angle.csv", ["CT", "theta0_deg", "CQ", "lambda"],
      """Hover blade-element momentum theory, small angles (Johnson 1980, 2.4 and 2.6; trust A):
sigma 0.08, a = 2 pi, cd0 0.011, twist -10 deg, root cutout 0.15, tip loss B = 0.97, uniform
inflow lambda = sqrt(CT/2); theta0 from the closed-form thrust, CQ = CT lambda + sigma cd0 (1 - r0^4) / 8.""",
      rows)
print("wrote bemt_hover_small_angle.csv")

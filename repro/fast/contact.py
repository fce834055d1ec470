"""The corner-spring contact and the energy book of the compiled loop, in numba.

The same laws as ``repro.sim.contact.CornerSprings`` (the reference; its docstring states them)
and ``repro.sim.energy.EnergyBook``, on the arrays of ``repro.fast.kinematics``: per corner the
normal force f_n = max(0, k d - c v_z) for penetration d = ground_z - p_z > 0, a tangential
spring-damper to an anchor set at touchdown, limited by Coulomb friction |f_t| <= mu f_n with the
anchor sliding at the limit. The differences are in how the forces reach DART: instead of one
``addExtForce`` and one ``addExtTorque`` per foot, each foot's wrench [M; F] about its origin
enters the generalized forces as J^T [M; F] (J the foot's world Jacobian at its origin), and so
does the push on the pelvis origin; the simulator then gets one ``setForces`` per step. The two
are the same forces (DART maps an external force through the same Jacobian); the results agree to
rounding (tests/test_compiled_loop.py).
"""
from __future__ import annotations

import numba
import numpy as np


@numba.njit(cache=True)
def corners(T, V, feet, corners_local, P, Vc):
    """World positions P and velocities Vc ((n_feet*4) x 3, m and m/s) of the sole corners.

    p = R c + o, v = v_o + w x (p - o), with T (nb x 4 x 4) and V (nb x 6, [w; v_o]) of every
    body and ``feet`` the body indices of the soles.
    """
    for k in range(feet.shape[0]):
        b = feet[k]
        for i in range(corners_local.shape[1]):
            r = k * corners_local.shape[1] + i
            c = corners_local[k, i]
            for a in range(3):
                P[r, a] = T[b, a, 0] * c[0] + T[b, a, 1] * c[1] + T[b, a, 2] * c[2] + T[b, a, 3]
            dx, dy, dz = P[r, 0] - T[b, 0, 3], P[r, 1] - T[b, 1, 3], P[r, 2] - T[b, 2, 3]
            w = V[b]
            Vc[r, 0] = w[3] + (w[1] * dz - w[2] * dy)
            Vc[r, 1] = w[4] + (w[2] * dx - w[0] * dz)
            Vc[r, 2] = w[5] + (w[0] * dy - w[1] * dx)


@numba.njit(cache=True)
def corner_forces(P, Vc, params, anchor, F, active):
    """Forces of the ground on the robot at each corner (N), into F; ``active`` the touching corners.

    ``params`` = (ground_z, k, c, k_t, c_t, mu); ``anchor`` ((n_feet*4) x 2, m) holds the
    tangential rest points, NaN in the air, and is updated (set at touchdown, slid on slip).
    """
    ground, k, c, kt, ct, mu = params[0], params[1], params[2], params[3], params[4], params[5]
    for r in range(P.shape[0]):
        if not P[r, 2] < ground:
            active[r] = False
            anchor[r, 0] = np.nan
            anchor[r, 1] = np.nan
            F[r, 0] = F[r, 1] = F[r, 2] = 0.0
            continue
        active[r] = True
        if np.isnan(anchor[r, 0]):
            anchor[r, 0] = P[r, 0]
            anchor[r, 1] = P[r, 1]
        fx = -kt * (P[r, 0] - anchor[r, 0]) - ct * Vc[r, 0]
        fy = -kt * (P[r, 1] - anchor[r, 1]) - ct * Vc[r, 1]
        fn = max(-k * (P[r, 2] - ground) - c * Vc[r, 2], 0.0)
        norm = np.sqrt(fx * fx + fy * fy)
        limit = mu * fn
        if norm > limit:  # slip: the spring held at the friction limit, the anchor slides
            s = limit / norm
            fx *= s
            fy *= s
            anchor[r, 0] = P[r, 0] + fx / kt
            anchor[r, 1] = P[r, 1] + fy / kt
        F[r, 0], F[r, 1], F[r, 2] = fx, fy, fn


@numba.njit(cache=True)
def generalized_forces(T, J, feet, n_corners, P, F, push, pelvis, tau, out):
    """out = [0; tau] + sum over feet J_k^T [M_k; F_k] + J_pelvis^T [0; push] (N, N m).

    F_k = sum of the foot's corner forces, M_k = sum (p_i - o_k) x f_i about its origin o_k.
    """
    n = out.shape[0]
    n_base = n - tau.shape[0]
    for j in range(n_base):
        out[j] = 0.0
    for j in range(tau.shape[0]):
        out[n_base + j] = tau[j]
    w = np.empty(6)
    for k in range(feet.shape[0]):
        b = feet[k]
        for a in range(6):
            w[a] = 0.0
        for i in range(n_corners):
            r = k * n_corners + i
            dx, dy, dz = P[r, 0] - T[b, 0, 3], P[r, 1] - T[b, 1, 3], P[r, 2] - T[b, 2, 3]
            fx, fy, fz = F[r, 0], F[r, 1], F[r, 2]
            w[0] += dy * fz - dz * fy
            w[1] += dz * fx - dx * fz
            w[2] += dx * fy - dy * fx
            w[3] += fx
            w[4] += fy
            w[5] += fz
        for j in range(n):
            s = 0.0
            for a in range(6):
                s += J[b, a, j] * w[a]
            out[j] += s
    if push[0] != 0.0 or push[1] != 0.0 or push[2] != 0.0:
        for j in range(n):
            out[j] += J[pelvis, 3, j] * push[0] + J[pelvis, 4, j] * push[1] + J[pelvis, 5, j] * push[2]


# The energy book's state: works (J) and the pending step (the one just taken, waiting for the
# velocities after it), laid out in one float array so that numba functions can update it.
W_JOINTS, W_CONTACT, W_PUSH, W_FLOW, PENDING, P_J, P_C, P_P, PUSHED = range(9)
BOOK_SIZE = 9


@numba.njit(cache=True)
def book_settle(book, dt, dq, Vc, v_pelvis, damping, damped, tau0, dq0, F0, push0):
    """Add the pending step's work with the velocities after it (``repro.sim.energy`` formulas)."""
    if book[PENDING] == 0.0:
        return
    h = 0.5 * dt
    s = 0.0
    for j in range(dq.shape[0]):
        s += tau0[j] * dq[j]
    w_j = h * (book[P_J] + s)
    if damped:  # DART's damping force is implicit: -c dq_after, at the mean rate
        s = 0.0
        for j in range(dq.shape[0]):
            s += damping[j] * dq[j] * (dq0[j] + dq[j])
        w_j -= h * s
    s = 0.0
    for r in range(F0.shape[0]):
        s += F0[r, 0] * Vc[r, 0] + F0[r, 1] * Vc[r, 1] + F0[r, 2] * Vc[r, 2]
    w_c = h * (book[P_C] + s)
    w_p = 0.0
    if book[PUSHED] != 0.0:
        w_p = h * (book[P_P] + push0[0] * v_pelvis[0] + push0[1] * v_pelvis[1] + push0[2] * v_pelvis[2])
    book[W_JOINTS] += w_j
    book[W_CONTACT] += w_c
    book[W_PUSH] += w_p
    book[W_FLOW] += abs(w_j) + abs(w_c) + abs(w_p)
    book[PENDING] = 0.0


@numba.njit(cache=True)
def book_step(book, dt, dq, Vc, v_pelvis, damping, damped, tau, F, push, tau0, dq0, F0, push0):
    """Before a physics step with joint torques ``tau``, corner forces F and ``push``: settle, then pend."""
    book_settle(book, dt, dq, Vc, v_pelvis, damping, damped, tau0, dq0, F0, push0)
    s = 0.0
    for j in range(dq.shape[0]):
        tau0[j] = tau[j]
        dq0[j] = dq[j]
        s += tau[j] * dq[j]
    book[P_J] = s
    s = 0.0
    for r in range(F.shape[0]):
        for a in range(3):
            F0[r, a] = F[r, a]
        s += F[r, 0] * Vc[r, 0] + F[r, 1] * Vc[r, 1] + F[r, 2] * Vc[r, 2]
    book[P_C] = s
    pushed = push[0] != 0.0 or push[1] != 0.0 or push[2] != 0.0
    book[PUSHED] = 1.0 if pushed else 0.0
    for a in range(3):
        push0[a] = push[a]
    book[P_P] = push[0] * v_pelvis[0] + push[1] * v_pelvis[1] + push[2] * v_pelvis[2] if pushed else 0.0
    book[PENDING] = 1.0

"""One row of trace.csv (shared/CONTRACT.md's columns), the same code in both loops.

A row has two halves. The kinematic half (``row_fill``, a numba kernel) is computed from the robot's
state and the contact: CoM and its velocity, the mean ground force and push since the last row, the
measured ZMP, the HAT's and the pelvis' attitude, the soles' poses and contact flags, q, dq, tau and
the commanded forces' two checks. The other half comes from the controller and the scenario (the
references, the swing target, the QP's result, the commanded forces' ZMP and reaction, the energy
book, the scenario's own columns); ``assemble`` splices the two into the columns' order. The
compiled loop (``repro.fast.loop``) calls ``row_fill`` on its own kinematics inside its step; the
Python loop (``repro.run.Logger``) on DART's transforms of the four bodies the row reads.
"""
from __future__ import annotations

import math


from repro.jit import njit
import numpy as np


def _starts(*sizes: int) -> tuple[int, ...]:
    """The start of each segment of sizes ``sizes``, then the total length."""
    out, o = [], 0
    for n in sizes:
        out.append(o)
        o += n
    return (*out, o)


# The kinematic row of ``row_fill`` in the segments ``assemble`` splices the references between: CoM and its
# velocity (6); ground force, measured and desired ZMP, HAT roll/pitch/yaw (10); base position, quaternion, yaw
# and per foot its sole's centre, roll/pitch/yaw and contact flag (3 + 4 + 1 + 2 x 7); push (3), then q, dq,
# tau (3 n) and the commanded forces' pulling and cone counts (2).
RW_COM, RW_GRF, RW_BASE, RW_PUSH, RW_JOINTS = _starts(6, 10, 3 + 4 + 1 + 2 * 7, 3)
ROW_FIXED = RW_JOINTS + 2  # kinematic row entries besides q, dq, tau (43): the segments and the two counts
ACC_SIZE = 7  # the row's sums since the last row: ground force (3, N), push (3, N), physics steps (1)


@njit(error_model="python")
def _rpy(R, out, o):
    """``repro.control.rotations.rpy_from_matrix`` into out[o:o+3]: (roll, pitch, yaw), R = Rz Ry Rx, rad."""
    out[o + 1] = math.asin(min(max(-R[2, 0], -1.0), 1.0))
    out[o] = math.atan2(R[2, 1], R[2, 2])
    out[o + 2] = math.atan2(R[1, 0], R[0, 0])


@njit(error_model="python")
def _quaternion(R, out, o):
    """``repro.control.rotations.quaternion_from_matrix`` (w, x, y, z), w >= 0, into out[o:o+4]."""
    w = math.sqrt(max(0.0, 1.0 + R[0, 0] + R[1, 1] + R[2, 2])) / 2.0
    x = math.copysign(math.sqrt(max(0.0, 1.0 + R[0, 0] - R[1, 1] - R[2, 2])) / 2.0, R[2, 1] - R[1, 2])
    y = math.copysign(math.sqrt(max(0.0, 1.0 - R[0, 0] + R[1, 1] - R[2, 2])) / 2.0, R[0, 2] - R[2, 0])
    z = math.copysign(math.sqrt(max(0.0, 1.0 - R[0, 0] - R[1, 1] + R[2, 2])) / 2.0, R[1, 0] - R[0, 1])
    norm = math.sqrt(w * w + x * x + y * y + z * z)
    out[o], out[o + 1], out[o + 2], out[o + 3] = w / norm, x / norm, y / norm, z / norm


@njit(error_model="python")
def row_fill(row, T, com, com_vel, q, dq, tau, F, P_last, active, acc, zmp_des, f_S, alpha, mu, feet, centres,
             hat, nc_foot):
    """The kinematic half of a trace row into ``row`` (ROW_FIXED + 3 n entries, the RW_* segments); resets ``acc``.

    T (nb x 4 x 4): world transforms of a set of bodies, the pelvis (the model's root) at index 0, the
    HAT at ``hat``, the soles at ``feet``; com, com_vel (m, m/s); q, dq (base then joints) and tau (N m)
    of the n joints; F, P_last, active: the corner forces (N), their points (m) and contact flags of
    the last physics step; acc: the sums since the last row (ACC_SIZE); zmp_des (m); the commanded
    forces f_S (N, on the ground; its first ``alpha`` rows) with the friction coefficient mu;
    ``centres`` (n_feet x 3, m) the sole centres in the feet's frames, ``nc_foot`` corners per foot.

    Entries: com (3), com velocity (3); mean ground force since the last row (3), measured ZMP (2, the
    centre of pressure of the touching corners' vertical forces, NaN when they carry 1 N or less),
    desired ZMP (2); HAT roll, pitch, yaw (3); base position (3), quaternion (4), yaw (1); per foot
    sole centre (3), roll, pitch, yaw (3), contact (1); mean push (3); q, dq, tau of the joints;
    commanded points pulling (n_j = -f_zSj < 0) and pushing points outside the Coulomb cone
    (|f_t,j| > mu n_j + 1e-9 N).
    """
    for a in range(3):
        row[a], row[3 + a] = com[a], com_vel[a]
    m = max(acc[6], 1.0)
    for a in range(3):
        row[6 + a] = acc[a] / m
    fz, mx, my = 0.0, 0.0, 0.0
    for r in range(F.shape[0]):
        if active[r]:
            fz += F[r, 2]
    if fz > 1.0:
        for r in range(F.shape[0]):
            if active[r]:
                mx += P_last[r, 0] * F[r, 2]
                my += P_last[r, 1] * F[r, 2]
        row[9], row[10] = mx / fz, my / fz
    else:
        row[9], row[10] = np.nan, np.nan
    row[11], row[12] = zmp_des[0], zmp_des[1]
    _rpy(T[hat], row, 13)
    for a in range(3):
        row[16 + a] = T[0, a, 3]
    _quaternion(T[0], row, 19)
    row[23] = math.atan2(T[0, 1, 0], T[0, 0, 0])  # base yaw, as rpy_from_matrix
    o = 24
    for k in range(feet.shape[0]):
        Tb = T[feet[k]]
        c = centres[k]
        for a in range(3):
            row[o + a] = Tb[a, 0] * c[0] + Tb[a, 1] * c[1] + Tb[a, 2] * c[2] + Tb[a, 3]
        _rpy(Tb, row, o + 3)
        touching = False
        for i in range(nc_foot):
            touching = touching or active[k * nc_foot + i]
        row[o + 6] = 1.0 if touching else 0.0
        o += 7
    for a in range(3):
        row[o + a] = acc[3 + a] / m
    o += 3
    n = tau.shape[0]
    nb = q.shape[0] - n
    for j in range(n):
        row[o + j], row[o + n + j], row[o + 2 * n + j] = q[nb + j], dq[nb + j], tau[j]
    o += 3 * n
    pull, outside = 0, 0
    for r in range(alpha):
        normal = -f_S[r, 2]
        if normal < 0:
            pull += 1
        elif math.sqrt(f_S[r, 0] * f_S[r, 0] + f_S[r, 1] * f_S[r, 1]) > mu * normal + 1e-9:
            outside += 1
    row[o], row[o + 1] = pull, outside
    for a in range(ACC_SIZE):
        acc[a] = 0.0


def assemble(t: float, kinematic, refs, swing_target, qp_values, command_values, energy_values, extra_values) -> np.ndarray:
    """One trace row in the columns' order (``repro.traces.trace_columns``): ``row_fill``'s half with the rest spliced in.

    ``refs`` the tick's References (CoM, its x velocity, torso roll/pitch/yaw references); ``swing_target``
    (3, m, NaN in double support); ``qp_values`` the QP's last four columns (``repro.control.qp.qp_columns``);
    ``command_values`` (``repro.control.distribution.command_values``); ``energy_values``
    (``repro.sim.energy.COLUMNS``); ``extra_values`` the scenario's own columns.
    """
    k = kinematic
    return np.concatenate(((t,), k[RW_COM:RW_GRF], refs.com, refs.com_velocity[:1], k[RW_GRF:RW_BASE], refs.torso_rpy,
                           k[RW_BASE:RW_PUSH], swing_target, k[RW_PUSH:],
                           [*qp_values, *command_values, *energy_values, *extra_values]), dtype=float)

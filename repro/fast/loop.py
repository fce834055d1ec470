"""The compiled loop (``sim.loop: compiled``): one run of ``repro.run.python_loop``'s steps, compiled.

Per physics step the Python side reads q and dq from DART, makes one compiled call (``step``:
the kinematics of ``repro.fast.kinematics``, on a control tick the controller's tick
(``repro.control.controller.tick_forces`` and ``tick_torques``, the same compiled functions the
Python loop calls, here on the state of these kinematics), on a log tick the row's kinematic
entries, then the corner springs and the generalized forces of ``repro.sim.contact``, the energy book of
``repro.sim.energy``: the kernels the Python loop calls too), and hands the forces to DART (``setForces``, ``world.step()``). Per control
tick the scenario's references come from Python, as in the reference loop (walking's read the last
tick's Command, a ``snapshot`` of copies). With ``controller.distribution: qp`` a control step is three
compiled calls: ``step_forces`` up to f_S of eqs. 10-11 and 21, the QP step (``distribute_qp``: one compiled
call, daqp's C functions included), ``step_torques`` with the QP's f_S for the rest. The trace has the reference
loop's columns and meanings; its numbers agree with the reference loop's to rounding at first (the
kinematics and the contact are computed by other code) and then as two runs of a dynamical system
whose floating-point rounding differs (tests/test_compiled_loop.py, docs/performance.md).

Supported: the paper's controller with either distribution, floating points on up to
``MAX_FLOATING`` bodies, the flight branch, either contact: the corner springs (in the step) or DART's
constraint contact (its forces read after each ``world.step()``); not the perturbations that give the
controller its own model (``repro.fast.unsupported_reason``, which ``load_config`` applies).
"""
from __future__ import annotations

import time

from repro.jit import njit
import numpy as np
from numpy.linalg import LinAlgError

from repro.control.distribution import COMMAND_COLUMNS, command_values
from repro.control.qp import TRACE_COLUMNS as QP_COLUMNS, qp_columns
from repro.errors import ConfigError
from repro.interrupt import STOP
from repro.loops import (FALL_BODIES, FALL_CLEARANCE, FALL_HEIGHT_RATIO, LoopResult, controller_failed, fall_reason, non_finite,
                         step_counts, stopped)
from repro.control.controller import (FLOATING, MAX_FLOATING, MAX_FLOATING_POINTS, REFS, Controller, distribute_qp,
                                      floating_layout, pack_joint_torque, pack_refs, pack_targets, snapshot, tick_forces,
                                      tick_torques)
from repro.fast.kinematics import jacobian_bodies, kinematics, tree_from_skeleton
from repro.model.robot import SIDES
from repro.sim import contact as cs, energy
from repro.sim.perturb import clamp_torques
from repro.scenarios.base import Scenario
from repro.sim.ground import GROUND_Z
from repro.trace_row import ACC_SIZE, ROW_FIXED, assemble, row_fill


class Block:
    """Named arrays laid out in one flat array, so that a compiled function gets them as one argument.

    ``Block(float, [("T", (18, 4, 4)), ...])``: ``block.T`` is a view into ``block.data``, and
    ``block.offsets[i]`` the start of the i-th array, which the compiled side reshapes again.
    """

    def __init__(self, dtype, spec):
        self.names = [name for name, _ in spec]
        sizes = [int(np.prod(shape)) for _, shape in spec]
        self.offsets = np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64)
        self.data = np.zeros(int(self.offsets[-1]), dtype=dtype)
        for (name, shape), o, size in zip(spec, self.offsets, sizes):
            setattr(self, name, self.data[o:o + size].reshape(shape))


# The arrays of one run, in block order; ``step`` finds the i-th at ``offsets[i]`` (F_*, I_*).
FLOATS = ("T_pj", "T_cj_inv", "axis", "mass", "com_local",  # the tree (repro.fast.kinematics)
          "T", "J", "V", "com", "com_vel", "J_com",  # its kinematics
          "corners", "centres", "P", "Vc", "P_last", "contact", "anchor", "F",  # the soles and the corner springs
          "book", "damping", "tau0", "dq0", "F0", "push0",  # the energy book (DART's passive joint damping)
          "r_C", "v_C", "Jc", "T_feet", "J_feet", "R_pel", "w_pel", "R_hat", "w_hat", "J_hat",  # tick's
          "dq_j", "T_flo", "J_flo", "V_flo", "flo", "damping_c",  # inputs
          "tau", "f_P", "zmp_des", "zmp_raw", "zmp_bal", "f_S", "f_F", "r_F", "v_F", "points", "work",  # and outputs
          "row", "gen", "acc", "scalars",  # a row's kinematic entries, the generalized forces, the row's sums
          "tau_a",  # the tick's eq. 12 tau_a (References.joint_torque)
          "peak",  # max |tau| over the ticks whose torque is applied as computed (Perturbation.record's, once at the end)
          "limit")  # N m, the clamp of the applied torques (sim.torque_limits, perturb.torque_limit_scale); inf: none
(F_T_PJ, F_T_CJ_INV, F_AXIS, F_MASS, F_COM_LOCAL, F_T, F_J, F_V, F_COM, F_COM_VEL, F_J_COM, F_CORNERS, F_CENTRES,
 F_P, F_VC, F_P_LAST, F_CONTACT, F_ANCHOR, F_F, F_BOOK, F_DAMPING, F_TAU0, F_DQ0, F_F0, F_PUSH0, F_R_C, F_V_C, F_JC,
 F_T_FEET, F_J_FEET, F_R_PEL, F_W_PEL, F_R_HAT, F_W_HAT, F_J_HAT, F_DQ_J, F_T_FLO, F_J_FLO, F_V_FLO, F_FLO,
 F_DAMPING_C, F_TAU, F_F_P, F_ZMP_DES, F_ZMP_RAW, F_ZMP_BAL, F_F_S, F_F_F, F_R_F, F_V_F, F_POINTS, F_WORK, F_ROW, F_GEN,
 F_ACC, F_SCALARS, F_TAU_A, F_PEAK, F_LIMIT) = range(len(FLOATS))
# the entries of ``scalars``; S_DART: 1.0 under DART's constraint contact (``sim.contact.model: dart``), whose forces
# come from DART after each step into F, P_last and active
S_DT, S_DAMPED, S_MU, S_ALPHA, S_TAU_Z, S_BETA, S_DART, N_SCALARS = range(8)
# the tree's (its Jacobians' columns too), the bodies whose Jacobians every step needs (the soles and the pelvis,
# for the generalized forces, and their ancestors), the soles' bodies, the support (its count, then 0 left /
# 1 right), the floating bodies' skeleton indices, the torso joints, the HAT body
INTS = ("parent", "dof", "jtype", "col_ptr", "cols", "jac", "feet", "support", "fl_body", "torso", "hat")
(I_PARENT, I_DOF, I_JTYPE, I_COL_PTR, I_COLS, I_JAC, I_FEET, I_SUPPORT, I_FL_BODY, I_TORSO, I_HAT) = range(len(INTS))
# The tick's named records go beside the blocks (repro.control.controller): refs (REFS), par (PAR) and fl
# (MAX_FLOATING FLOATING records), so that a call takes (fb, ib, fo, io, dims, refs, par, fl, ...). Their dtypes are
# the same for every model, so each compiled function has one type signature per contact and distribution path.
NFP = MAX_FLOATING * MAX_FLOATING_POINTS  # rows of the floating points' buffers


@njit(error_model="python")
def _v1(a, off, i, n0):
    return a[off[i]:off[i] + n0]


@njit(error_model="python")
def _v2(a, off, i, n0, n1):
    return a[off[i]:off[i] + n0 * n1].reshape((n0, n1))


@njit(error_model="python")
def _v3(a, off, i, n0, n1, n2):
    return a[off[i]:off[i] + n0 * n1 * n2].reshape((n0, n1, n2))


@njit(error_model="python")
def _v4(a, off, i, n0, n1, n2, n3):
    return a[off[i]:off[i] + n0 * n1 * n2 * n3].reshape((n0, n1, n2, n3))


@njit(error_model="python")
def controller_inputs(T, V, J, J_com, com, com_vel, dq, feet, hat, fl, fl_body, r_C, v_C, Jc, T_feet, J_feet, R_pel,
                      w_pel, R_hat, w_hat, J_hat, dq_joints, T_flo, J_flo, V_flo):
    """The ``repro.control.controller.State`` of the tick (joint columns only) from the kinematics' buffers; the
    floating bodies those of fl_body whose fl slot has points."""
    n_base = dq.shape[0] - dq_joints.shape[0]
    for a in range(3):
        r_C[a], v_C[a] = com[a], com_vel[a]
        w_pel[a], w_hat[a] = V[0, a], V[hat, a]
        for b in range(3):
            R_pel[a, b], R_hat[a, b] = T[0, a, b], T[hat, a, b]
        for j in range(dq_joints.shape[0]):
            Jc[a, j] = J_com[a, n_base + j]
    for k in range(feet.shape[0]):
        for a in range(4):
            for b in range(4):
                T_feet[k, a, b] = T[feet[k], a, b]
        for a in range(6):
            for j in range(dq_joints.shape[0]):
                J_feet[k, a, j] = J[feet[k], a, n_base + j]
    for b in range(fl.shape[0]):
        if fl[b].k == 0:
            continue
        i = fl_body[b]
        for a in range(4):
            for c in range(4):
                T_flo[b, a, c] = T[i, a, c]
        for a in range(6):
            V_flo[b, a] = V[i, a]
            for j in range(dq_joints.shape[0]):
                J_flo[b, a, j] = J[i, a, n_base + j]
    for a in range(6):
        for j in range(dq_joints.shape[0]):
            J_hat[a, j] = J[hat, a, n_base + j]
    for j in range(dq_joints.shape[0]):
        dq_joints[j] = dq[n_base + j]


@njit(error_model="python")
def _sense(fb, ib, fo, io, dims, fl, q, dq, control, full):
    """The kinematics of (q, dq), the sole corners and, on a control tick, the controller's inputs.

    ``full`` (a control or a log tick): every body's Jacobian, the CoM, its velocity and Jacobian; otherwise
    the transforms and velocities, and the Jacobians of the ``jac`` bodies only (what the corners and the
    generalized forces read).
    """
    nb, nd, n, nf, ncf = dims[0], dims[1], dims[2], dims[3], dims[4]
    nc = nf * ncf
    T, J, V = _v3(fb, fo, F_T, nb, 4, 4), _v3(fb, fo, F_J, nb, 6, nd), _v2(fb, fo, F_V, nb, 6)
    com, com_vel, J_com = _v1(fb, fo, F_COM, 3), _v1(fb, fo, F_COM_VEL, 3), _v2(fb, fo, F_J_COM, 3, nd)
    kinematics(_v1(ib, io, I_PARENT, nb), _v1(ib, io, I_DOF, nb), _v1(ib, io, I_JTYPE, nb),
               _v3(fb, fo, F_T_PJ, nb, 4, 4), _v3(fb, fo, F_T_CJ_INV, nb, 4, 4), _v2(fb, fo, F_AXIS, nb, 3),
               _v1(fb, fo, F_MASS, nb), _v2(fb, fo, F_COM_LOCAL, nb, 3), _v1(ib, io, I_COL_PTR, nb + 1),
               ib[io[I_COLS]:io[I_COLS + 1]], q, dq, T, J, V, com, com_vel, J_com, _v1(ib, io, I_JAC, nb), full)
    feet = _v1(ib, io, I_FEET, nf)
    cs.corners(T, V, feet, _v3(fb, fo, F_CORNERS, nf, ncf, 3), _v2(fb, fo, F_P, nc, 3), _v2(fb, fo, F_VC, nc, 3))
    if control:
        controller_inputs(T, V, J, J_com, com, com_vel, dq, feet, ib[io[I_HAT]], fl,
                          _v1(ib, io, I_FL_BODY, MAX_FLOATING), _v1(fb, fo, F_R_C, 3),
                          _v1(fb, fo, F_V_C, 3), _v2(fb, fo, F_JC, 3, n), _v3(fb, fo, F_T_FEET, nf, 4, 4),
                          _v3(fb, fo, F_J_FEET, nf, 6, n), _v2(fb, fo, F_R_PEL, 3, 3),
                          _v1(fb, fo, F_W_PEL, 3), _v2(fb, fo, F_R_HAT, 3, 3), _v1(fb, fo, F_W_HAT, 3),
                          _v2(fb, fo, F_J_HAT, 6, n), _v1(fb, fo, F_DQ_J, n), _v3(fb, fo, F_T_FLO, MAX_FLOATING, 4, 4),
                          _v3(fb, fo, F_J_FLO, MAX_FLOATING, 6, n), _v2(fb, fo, F_V_FLO, MAX_FLOATING, 6))


@njit(error_model="python")
def _support(ib, io):
    """The supporting feet's indices (refs.support's order)."""
    return ib[io[I_SUPPORT] + 1:io[I_SUPPORT] + 1 + ib[io[I_SUPPORT]]]


@njit(error_model="python")
def _forces(fb, ib, fo, io, dims, refs, par, fl):
    """``repro.control.controller.tick_forces`` on the block: f_S of eqs. 10-11 and 21, the support points; alpha,
    tau_z and beta into the scalars."""
    n, nf, ncf = dims[2], dims[3], dims[4]
    sc = _v1(fb, fo, F_SCALARS, N_SCALARS)
    sc[S_ALPHA], sc[S_TAU_Z], sc[S_BETA] = tick_forces(
        _v1(fb, fo, F_R_C, 3), _v1(fb, fo, F_V_C, 3), _v3(fb, fo, F_T_FEET, nf, 4, 4), _v2(fb, fo, F_R_PEL, 3, 3),
        _v1(fb, fo, F_W_PEL, 3), _v3(fb, fo, F_T_FLO, MAX_FLOATING, 4, 4), _v2(fb, fo, F_V_FLO, MAX_FLOATING, 6),
        _support(ib, io), fl, refs,
        _v4(fb, fo, F_FLO, MAX_FLOATING, 3, MAX_FLOATING_POINTS, 3), _v3(fb, fo, F_CORNERS, nf, ncf, 3),
        par, _v1(fb, fo, F_F_P, 3), _v1(fb, fo, F_ZMP_DES, 2), _v1(fb, fo, F_ZMP_RAW, 2),
        _v1(fb, fo, F_ZMP_BAL, 2), _v2(fb, fo, F_F_S, 2 * ncf, 3), _v2(fb, fo, F_F_F, NFP, 3),
        _v2(fb, fo, F_R_F, NFP, 3), _v2(fb, fo, F_V_F, NFP, 3), _v2(fb, fo, F_POINTS, 2 * ncf, 3),
        _v2(fb, fo, F_WORK, 6 * ncf, 2))


@njit(error_model="python")
def _torques(fb, ib, fo, io, dims, refs, par, fl):
    """``repro.control.controller.tick_torques`` on the block: tau from the (distributed) f_S."""
    n, nf, ncf = dims[2], dims[3], dims[4]
    tick_torques(_v2(fb, fo, F_JC, 3, n), _v3(fb, fo, F_T_FEET, nf, 4, 4), _v3(fb, fo, F_J_FEET, nf, 6, n),
                 _v2(fb, fo, F_R_PEL, 3, 3), _v1(fb, fo, F_W_PEL, 3),
                 _v2(fb, fo, F_R_HAT, 3, 3), _v1(fb, fo, F_W_HAT, 3), _v2(fb, fo, F_J_HAT, 6, n),
                 _v1(fb, fo, F_DQ_J, n), _v3(fb, fo, F_T_FLO, MAX_FLOATING, 4, 4),
                 _v3(fb, fo, F_J_FLO, MAX_FLOATING, 6, n), _v2(fb, fo, F_V_FLO, MAX_FLOATING, 6), _support(ib, io),
                 fl, refs, _v1(fb, fo, F_TAU_A, n), ncf,
                 par, _v1(fb, fo, F_DAMPING_C, n), ib[io[I_TORSO]:io[I_TORSO + 1]],
                 _v1(fb, fo, F_TAU, n), _v2(fb, fo, F_F_S, 2 * ncf, 3), _v2(fb, fo, F_F_F, NFP, 3),
                 _v2(fb, fo, F_R_F, NFP, 3), _v2(fb, fo, F_POINTS, 2 * ncf, 3))


@njit(error_model="python")
def _finish(fb, ib, fo, io, dims, q, dq, active, log, push):
    """The rest of a physics step: on a log tick the row's kinematic entries, then the corner forces, the
    energy book, the generalized forces and the row's sums.

    Under DART's contact (S_DART) F, P_last and active hold DART's contact of the last step (``compiled_loop``
    writes them after each step, with the row's sums): no corner springs, the energy book without the contact's
    work (NaN corner velocities, as the Python loop's), the generalized forces of the torques and the push only."""
    nb, nd, n, nf, ncf = dims[0], dims[1], dims[2], dims[3], dims[4]
    nc = nf * ncf
    sc = _v1(fb, fo, F_SCALARS, N_SCALARS)
    T, J, V = _v3(fb, fo, F_T, nb, 4, 4), _v3(fb, fo, F_J, nb, 6, nd), _v2(fb, fo, F_V, nb, 6)
    feet = _v1(ib, io, I_FEET, nf)
    P, Vc, F = _v2(fb, fo, F_P, nc, 3), _v2(fb, fo, F_VC, nc, 3), _v2(fb, fo, F_F, nc, 3)
    tau = _v1(fb, fo, F_TAU, n)
    acc, P_last = _v1(fb, fo, F_ACC, 7), _v2(fb, fo, F_P_LAST, nc, 3)
    if log:
        row_fill(_v1(fb, fo, F_ROW, ROW_FIXED + 3 * n), T, _v1(fb, fo, F_COM, 3), _v1(fb, fo, F_COM_VEL, 3), q,
                 dq, tau, F, P_last, active, acc, _v1(fb, fo, F_ZMP_DES, 2), _v2(fb, fo, F_F_S, 2 * ncf, 3),
                 int(sc[S_ALPHA]), sc[S_MU], feet, _v2(fb, fo, F_CENTRES, nf, 3), ib[io[I_HAT]], ncf)
    dart = sc[S_DART] != 0.0
    if dart:
        for r in range(nc):
            for a in range(3):
                Vc[r, a] = np.nan
    else:
        cs.corner_forces(P, Vc, _v1(fb, fo, F_CONTACT, 6), _v2(fb, fo, F_ANCHOR, nc, 2), F, active)
    energy.book_step(_v1(fb, fo, F_BOOK, energy.BOOK_SIZE), sc[S_DT], dq[nd - n:], Vc, V[0, 3:], _v1(fb, fo, F_DAMPING, n),
                 sc[S_DAMPED] != 0.0, tau, F, push, _v1(fb, fo, F_TAU0, n), _v1(fb, fo, F_DQ0, n),
                 _v2(fb, fo, F_F0, nc, 3), _v1(fb, fo, F_PUSH0, 3))
    cs.generalized_forces(T, J, feet[:0] if dart else feet, ncf, P, F, push, 0, tau, _v1(fb, fo, F_GEN, nd))
    if dart:
        return
    for r in range(nc):
        for a in range(3):
            P_last[r, a] = P[r, a]
            acc[a] += F[r, a]
    for a in range(3):
        acc[3 + a] += push[a]
    acc[6] += 1.0


@njit(error_model="python")
def _peak(fb, fo, dims):
    """peak = max(peak, |tau|) entrywise, NaN kept (``np.maximum``'s): the applied torque's peaks
    (``repro.sim.perturb.Perturbation.record``, which the loop calls once with the result)."""
    n = dims[2]
    tau, peak = _v1(fb, fo, F_TAU, n), _v1(fb, fo, F_PEAK, n)
    for i in range(n):
        x = abs(tau[i])
        if x > peak[i] or x != x:
            peak[i] = x


@njit(error_model="python")
def _clamp(fb, fo, dims):
    """The block's tau through ``repro.sim.perturb.clamp_torques`` with the block's limits (inf: none), when the clamp
    is the only torque shaping of the run."""
    n = dims[2]
    clamp_torques(_v1(fb, fo, F_TAU, n), _v1(fb, fo, F_LIMIT, n))


@njit(error_model="python")
def step(fb, ib, fo, io, dims, refs, par, fl, q, dq, active, control, log, push):
    """One physics step's compiled work, before ``world.step()``: the kinematics of (q, dq), the
    controller on a control tick (its references already in the refs buffer; eq. 10's distribution),
    the kinematic part of a trace row on a log tick, then the corner forces, the energy book and the
    generalized forces.

    ``fb`` / ``ib`` the float / int blocks with offsets ``fo`` / ``io`` (the F_* / I_* orders);
    ``dims`` = (bodies, dofs, joints, feet, corners per foot).
    """
    _sense(fb, ib, fo, io, dims, fl, q, dq, control, control or log)
    if control:
        _forces(fb, ib, fo, io, dims, refs, par, fl)
        _torques(fb, ib, fo, io, dims, refs, par, fl)
        _clamp(fb, fo, dims)
        _peak(fb, fo, dims)
    _finish(fb, ib, fo, io, dims, q, dq, active, log, push)


@njit(error_model="python")
def step_forces(fb, ib, fo, io, dims, refs, par, fl, q, dq):
    """A control step with the QP, first part: ``step`` up to f_S of eqs. 10-11 and 21; returns alpha."""
    _sense(fb, ib, fo, io, dims, fl, q, dq, True, True)
    _forces(fb, ib, fo, io, dims, refs, par, fl)
    return int(fb[fo[F_SCALARS] + S_ALPHA])


@njit(error_model="python")
def step_torques(fb, ib, fo, io, dims, refs, par, fl, q, dq, active, log, push):
    """A control step with the QP, second part, the QP's f_S in the block: tau (eqs. 12, 24, the pelvis hold),
    then the rest of ``step``."""
    _torques(fb, ib, fo, io, dims, refs, par, fl)
    _clamp(fb, fo, dims)
    _peak(fb, fo, dims)
    _finish(fb, ib, fo, io, dims, q, dq, active, log, push)


# --- a control tick whose applied torque is not the computed one by a delay or noise (perturb.delay,
# perturb.torque_noise, with or without a clamp; repro.sim.perturb; a clamp alone is ``_clamp`` in the step): the
# tick's compiled work split around the torques. ``step`` computes the
# torques and turns them into generalized forces in one call; here the tick is ``step_forces`` (kinematics, f_S),
# ``torques_only`` (eqs. 12, 24, the pelvis hold), the perturbation in Python on the torque buffer, then
# ``finish_only`` (the row, the corner springs, the energy book, the generalized forces with the applied torques).
# The steps between ticks hold the applied torques (``step`` with ``control`` False reads the same buffer).
@njit(error_model="python")
def torques_only(fb, ib, fo, io, dims, refs, par, fl):
    """``_torques``: tau from the block's f_S, into the block's tau."""
    _torques(fb, ib, fo, io, dims, refs, par, fl)


@njit(error_model="python")
def finish_only(fb, ib, fo, io, dims, refs, par, fl, q, dq, active, log, push):
    """``_finish``: the rest of the physics step, with the block's (applied) tau."""
    _finish(fb, ib, fo, io, dims, q, dq, active, log, push)


@njit(error_model="python")
def _finite(a):
    for x in a:
        if not np.isfinite(x):
            return False
    return True


@njit(error_model="python")
def suspect(tau, F, q, dq, com, T, fall, com0_z):
    """Whether a log step may end the run: a non-finite torque, corner force, state or CoM, the CoM below
    FALL_HEIGHT_RATIO of com0_z, a ``fall`` body's origin below FALL_CLEARANCE, a velocity above 1e3. The loop
    asks ``repro.loops``' ``non_finite`` and ``fall_reason`` (which say why, or None) only then."""
    if not (_finite(tau) and _finite(q) and _finite(dq) and _finite(com) and _finite(F.ravel())):
        return True
    if com[2] < FALL_HEIGHT_RATIO * com0_z:
        return True
    for b in fall:
        if not T[b, 2, 3] >= FALL_CLEARANCE:
            return True
    for x in dq:
        if abs(x) > 1e3:
            return True
    return False


def shaped_torques(blocks, tau, perturbation, q, dq, active, log, push, forces_done: bool) -> None:
    """A control tick whose applied torque is ``perturbation.torques`` of the computed one (``tau`` the block's buffer).

    ``forces_done``: f_S is already in the block (the QP path ran ``step_forces`` and the QP).
    """
    if not forces_done:
        step_forces(*blocks, q, dq)
    torques_only(*blocks)
    tau[:] = perturbation.torques(tau.copy())
    finish_only(*blocks, q, dq, active, log, push)


@njit(error_model="python")
def dart_contact_into(points, forces, flags, F, P, active, acc, push, book) -> None:
    """DART's contact (``repro.sim.dart_contact``'s per-corner ``ContactState``: its points, forces and flags) into
    the corner buffers P, F and ``active``; with ``book`` (after a step) the row's sums too: acc[:3] += the forces'
    total, each column summed from 0.0 in row order (numpy's ``F.sum(axis=0)``, whose all -0.0 column gives +0.0),
    acc[3:6] += push, acc[6] += 1."""
    for r in range(F.shape[0]):
        for a in range(3):
            F[r, a], P[r, a] = forces[r, a], points[r, a]
        active[r] = flags[r]
    if book:
        for a in range(3):
            total = 0.0
            for r in range(F.shape[0]):
                total += F[r, a]
            acc[a] += total
            acc[3 + a] += push[a]
        acc[6] += 1.0


class Buffers:
    """The arrays one compiled run works on (``blocks`` is the argument tuple of ``step``), set up by ``buffers``."""

    def __init__(self, ctrl, fb, ib, dims, refs, fl, active, ncf):
        self.ctrl, self.fb, self.ib, self.dims, self.refs, self.fl, self.active = ctrl, fb, ib, dims, refs, fl, active
        self.ncf = ncf  # corners per sole
        self.blocks = fb.data, ib.data, fb.offsets, ib.offsets, dims, refs, ctrl.fixed[1], fl


def buffers(cfg, robot, sim) -> Buffers:
    """The float and int blocks of a compiled run of ``cfg`` on ``robot`` in ``sim``: the tree, the contact's
    constants, the controller's fixed parameters, every buffer ``step`` reads and writes (zero torques, no
    contact yet, no clamp: ``compiled_loop`` sets ``limit``)."""
    skel = robot.skel
    tree = tree_from_skeleton(skel)
    ctrl = Controller(robot, cfg.controller)
    corners_, par, damping_c, torso = ctrl.fixed
    feet_ = [robot.feet[s] for s in SIDES]
    nb, nd, n = len(tree.parent), skel.getNumDofs(), robot.n_joints
    nf, ncf = len(feet_), len(feet_[0].corners_local)
    nc = nf * ncf
    shapes = {"T_pj": (nb, 4, 4), "T_cj_inv": (nb, 4, 4), "axis": (nb, 3), "mass": nb, "com_local": (nb, 3),
              "T": (nb, 4, 4), "J": (nb, 6, nd), "V": (nb, 6), "com": 3, "com_vel": 3, "J_com": (3, nd),
              "corners": (nf, ncf, 3), "centres": (nf, 3), "P": (nc, 3), "Vc": (nc, 3), "P_last": (nc, 3),
              "contact": 6, "anchor": (nc, 2), "F": (nc, 3), "book": energy.BOOK_SIZE, "damping": n, "tau0": n,
              "dq0": n, "F0": (nc, 3), "push0": 3, "r_C": 3, "v_C": 3, "Jc": (3, n), "T_feet": (nf, 4, 4),
              "J_feet": (nf, 6, n), "R_pel": (3, 3), "w_pel": 3, "R_hat": (3, 3), "w_hat": 3,
              "J_hat": (6, n), "dq_j": n, "T_flo": (MAX_FLOATING, 4, 4), "J_flo": (MAX_FLOATING, 6, n),
              "V_flo": (MAX_FLOATING, 6), "flo": (MAX_FLOATING, 3, MAX_FLOATING_POINTS, 3),
              "damping_c": n, "tau": n, "f_P": 3, "zmp_des": 2, "zmp_raw": 2, "zmp_bal": 2, "f_S": (2 * ncf, 3),
              "f_F": (NFP, 3), "r_F": (NFP, 3), "v_F": (NFP, 3), "points": (2 * ncf, 3), "work": (6 * ncf, 2),
              "row": ROW_FIXED + 3 * n, "gen": nd, "acc": ACC_SIZE, "scalars": N_SCALARS, "tau_a": n, "peak": n,
              "parent": nb, "dof": nb, "jtype": nb, "col_ptr": nb + 1, "cols": len(tree.cols), "jac": nb, "feet": nf, "support": 1 + nf,
              "fl_body": MAX_FLOATING, "torso": len(torso), "hat": 1, "limit": n}
    fb = Block(np.float64, [(name, shapes[name]) for name in FLOATS])
    ib = Block(np.int64, [(name, shapes[name]) for name in INTS])
    fb.T_pj[:], fb.T_cj_inv[:], fb.axis[:], fb.mass[:], fb.com_local[:] = (tree.T_pj, tree.T_cj_inv, tree.axis,
                                                                          tree.mass, tree.com_local)
    fb.corners[:], fb.centres[:] = corners_, [f.centre_local for f in feet_]
    c = cfg.sim.contact
    fb.contact[:] = GROUND_Z, c.stiffness, c.damping, c.tangential_stiffness, c.tangential_damping, c.friction
    fb.anchor[:] = np.nan
    fb.damping[:] = [skel.getDof(i).getDampingCoefficient() for i in range(nd - n, nd)]
    fb.damping_c[:] = damping_c
    dart = c.model == "dart"
    fb.scalars[:] = cfg.sim.physics_step, float(fb.damping.any()), c.friction, 0.0, 0.0, 0.0, float(dart)
    ib.parent[:], ib.dof[:], ib.jtype[:] = tree.parent, tree.dof, tree.jtype
    ib.col_ptr[:], ib.cols[:] = tree.col_ptr, tree.cols
    ib.feet[:] = [f.body.getIndexInSkeleton() for f in feet_]
    ib.jac[:] = jacobian_bodies(tree.parent, [*ib.feet, 0])  # generalized_forces: the soles', the pelvis's
    ib.torso[:], ib.hat[:] = torso, skel.getBodyNode("hat").getIndexInSkeleton()
    dims = np.array([nb, nd, n, nf, ncf], dtype=np.int64)
    active = np.zeros(nc, dtype=np.bool_)
    refs, fl = np.zeros(1, dtype=REFS), np.zeros(MAX_FLOATING, dtype=FLOATING)
    return Buffers(ctrl, fb, ib, dims, refs, fl, active, ncf)


def compiled_loop(cfg, robot, sim, scenario, progress=None, perturbation=None):
    """``repro.run.python_loop`` with the compiled kinematics, contact, energy book and controller (``step``).

    ``perturbation`` (repro.sim.perturb): a delay or a torque clamp runs the control tick through
    ``shaped_torques``; every tick's applied torque goes to its peaks.
    """
    from repro.traces import trace_columns

    skel, world = robot.skel, sim.world
    bufs = buffers(cfg, robot, sim)
    ctrl, fb, ib, dims, active, ncf = bufs.ctrl, bufs.fb, bufs.ib, bufs.dims, bufs.active, bufs.ncf
    n, dart = robot.n_joints, cfg.sim.contact.model == "dart"
    columns = trace_columns(robot.joint_names, list(QP_COLUMNS) + COMMAND_COLUMNS + energy.COLUMNS + list(scenario.extra_columns))
    fall = [(skel.getBodyNode(name).getIndexInSkeleton(), name) for name in FALL_BODIES if skel.getBodyNode(name) is not None]
    fall_idx = np.array([b for b, _ in fall], dtype=np.int64)
    refs_flat, fl = bufs.refs.view(np.float64), bufs.fl  # pack_refs' view of the tick's REFS record
    flo, row, book, gen = fb.flo, fb.row, fb.book, fb.gen
    support = ()
    layout = None  # the floating bodies that fl and fl_body hold (``floating_layout``)
    tau_a_zero = False  # fb.tau_a holds zeros (a tick without References.joint_torque): the next such tick leaves it
    mass, g = robot.mass, energy.G
    no_push = np.zeros(3)
    pushes = type(scenario).push is not Scenario.push  # the base class's push is zeros: no call per step
    with_qp, reads_last = cfg.controller.distribution == "qp", scenario.reads_last_command
    # a clamp alone is done in the compiled step (``_clamp``); a delay or noise shapes the torques in Python
    clamp_only = perturbation is not None and perturbation.clamps_only
    fb.limit[:] = perturbation.limit if clamp_only else np.inf
    shaped = perturbation is not None and perturbation.shapes_torques and not clamp_only

    blocks = bufs.blocks
    q, dq = np.asarray(skel.getPositions()), np.asarray(skel.getVelocities())
    step(*blocks, q, dq, active, False, True, no_push)  # the contact state before the first step (the
    # reference loop's first evaluate), and the CoM (a log step's kinematics) for e0
    book[:] = 0.0  # ... which books no work
    if dart:  # DART's contacts of the initial configuration (no forces yet), as the reference loop's first evaluate
        s0 = sim.contact.detect()  # not ``evaluate``: its state would be completed by every after_step, a copy unused here
        dart_contact_into(s0.points, s0.forces, s0.active, fb.F, fb.P_last, active, fb.acc, no_push, False)
    e0 = float(skel.computeKineticEnergy()) + mass * g * float(fb.com[2])
    fb.acc[:] = 0.0
    n_steps, ctrl_every, log_every, prog_every = step_counts(cfg)
    com0_z = float(fb.com[2])
    timing = {"controller_s": 0.0, "contact_s": 0.0, "physics_s": 0.0}
    status, reason, t = "ok", None, 0.0
    error = None
    rows = []
    refs = last = qp = None
    clock = time.perf_counter
    dt = cfg.sim.physics_step
    t_refs = t_qp = t_dart = 0.0
    t_step, n_step = [0.0, 0.0, 0.0], [0, 0, 0]  # compiled step time and count: plain, control, log steps
    for k in range(n_steps + 1):
        t = k * dt
        control, log = k % ctrl_every == 0, k % log_every == 0
        if control and STOP.requested:
            status, reason = stopped(t)
            break
        t0 = clock()
        if control:
            act = active.tolist()
            refs = scenario.references(t, {"left": any(act[:ncf]), "right": any(act[ncf:2 * ncf])}, last)
            floating = refs.floating
            now = floating_layout(floating)
            if now != layout:  # the same floating bodies again: fl and fl_body hold them already
                try:
                    ib.fl_body[:len(floating)] = [b.getIndexInSkeleton() for b in ctrl.pack_layout(floating, fl)]
                except ValueError as exc:
                    raise ConfigError(f"{cfg.name}: sim.loop = compiled at t = {t:.3f} s: {exc}") from None
                layout = now
            pack_targets(floating, flo)
            pack_refs(refs, refs_flat)
            if refs.joint_torque is not None or not tau_a_zero:  # 0.3 us less a tick without tau_a (zeroing it)
                pack_joint_torque(refs, fb.tau_a)
                tau_a_zero = refs.joint_torque is None
            if refs.support != support:
                support = refs.support
                ib.support[:1 + len(support)] = [len(support)] + [SIDES.index(x) for x in support]
        push = scenario.push(t) if pushes and k < n_steps else no_push
        t1 = clock()
        q, dq = np.asarray(skel.getPositions()), np.asarray(skel.getVelocities())
        t_solve = 0.0
        try:
            if control and with_qp:  # the QP step (one compiled call) between the two compiled parts of the tick
                alpha = step_forces(*blocks, q, dq)
                t_solve = clock()
                qp = distribute_qp(cfg.controller, fb.f_S, fb.points, alpha, ctrl.qp_workspace, fb.f_P)
                t_solve = clock() - t_solve
                if shaped:
                    shaped_torques(blocks, fb.tau, perturbation, q, dq, active, log, push, True)
                else:
                    step_torques(*blocks, q, dq, active, log, push)
            elif control and shaped:
                shaped_torques(blocks, fb.tau, perturbation, q, dq, active, log, push, False)
            else:
                step(*blocks, q, dq, active, control, log, push)
        except LinAlgError as exc:  # e.g. a support polygon degenerated to a line
            status, reason = "diverged", f"diverged: controller failed ({exc})"
            break
        except Exception as exc:  # the controller's own failure: said, with the trace so far
            status, reason, error = controller_failed(t, exc)
            break
        t2 = clock()
        if control and reads_last:  # the Command the next tick's references read
            last = snapshot(fb.tau, fb.f_P, fb.zmp_des, fb.zmp_raw, fb.f_S, fb.points, fb.f_F, fb.zmp_bal,
                            int(fb.scalars[S_ALPHA]), fb.scalars[S_TAU_Z], int(fb.scalars[S_BETA]), qp)
        if log:
            e = float(skel.computeKineticEnergy()) + mass * g * float(fb.com[2])
            alpha = int(fb.scalars[S_ALPHA])
            rows.append(assemble(t, row, refs, scenario.swing_target(), qp_columns(qp, cfg.controller.qp.log_timing),
                                 command_values(fb.f_S[:alpha], fb.points[:alpha]), [e - e0, *book[:4].tolist()],
                                 scenario.extra_values()))
            reason = ((non_finite(t, joint_torques=fb.tau, contact_forces=fb.F, state=q, velocities=dq)
                       or fall_reason(fb.com, com0_z, ((name, fb.T[b, 2, 3]) for b, name in fall), dq))
                      if suspect(fb.tau, fb.F, q, dq, fb.com, fb.T, fall_idx, com0_z) else None)
            if reason is None and dart:
                reason = sim.fall_reason()  # a body other than the soles on the ground (DART's contacts)
            if reason is not None:
                status = "diverged" if reason.startswith("diverged") else "fell"
                break
        if k == n_steps:
            break
        if progress is not None and k % prog_every == 0:
            progress(t, cfg.duration)
        t3 = clock()
        skel.setForces(gen)
        world.step()
        if dart:  # the contact DART solved in this step, into the row's buffers and sums
            sim.contact.after_step()
            s1 = sim.contact.latest
            dart_contact_into(s1.points, s1.forces, s1.active, fb.F, fb.P_last, active, fb.acc, push, True)
        t4 = clock()
        t_refs += t1 - t0
        t_qp += t_solve
        kind = 2 if log else int(control)
        t_step[kind] += t2 - t1 - t_solve
        n_step[kind] += 1
        t_dart += t4 - t3
    if perturbation is not None:  # the peaks of the ticks that applied their computed torque (``_peak``)
        perturbation.record(fb.peak)
    # The compiled step does the controller and the contact in one call: the controller's share is
    # estimated as (mean control step - mean plain step) per tick, log steps at the control-step mean.
    extra = max(0.0, t_step[1] / max(n_step[1], 1) - t_step[0] / max(n_step[0], 1)) if n_step[0] and n_step[1] else 0.0
    ctrl_s = t_refs + t_qp + extra * (n_step[1] + n_step[2])
    timing.update(controller_s=ctrl_s, contact_s=sum(t_step) - extra * (n_step[1] + n_step[2]), physics_s=t_dart)
    if with_qp:
        timing["qp_s"] = t_qp  # of controller_s: the QP step (``distribute_qp``)
    return LoopResult(status, reason, t, columns, rows, timing, error)


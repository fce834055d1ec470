"""The compiled loop's control tick when the applied torque is not the computed one (``perturb.delay``,
``perturb.torque_limit_scale``; repro.sim.perturb): the tick's compiled work split around the torques.

``step`` computes the torques and turns them into generalized forces in one call; here the tick is
``repro.fast.loop.step_forces`` (kinematics, f_S), ``torques_only`` (eq. 12, 24, the pelvis hold), the
perturbation in Python on the torque buffer, then ``finish_only`` (the row, the corner springs, the
energy book, the generalized forces with the applied torques). The steps between ticks hold the
applied torques (``step`` with ``control`` False reads the same buffer).
"""
from __future__ import annotations

import numba

from repro.fast.loop import _finish, _torques, step_forces


@numba.njit(cache=True)
def torques_only(fb, ib, fo, io, dims):
    """``repro.fast.loop._torques``: tau from the block's f_S, into the block's tau."""
    _torques(fb, ib, fo, io, dims)


@numba.njit(cache=True)
def finish_only(fb, ib, fo, io, dims, q, dq, active, log, push):
    """``repro.fast.loop._finish``: the rest of the physics step, with the block's (applied) tau."""
    _finish(fb, ib, fo, io, dims, q, dq, active, log, push)


def shaped_torques(blocks, tau, perturbation, q, dq, active, log, push, forces_done: bool) -> None:
    """A control tick whose applied torque is ``perturbation.torques`` of the computed one (``tau`` the block's buffer).

    ``forces_done``: f_S is already in the block (the QP path ran ``step_forces`` and the QP).
    """
    if not forces_done:
        step_forces(*blocks, q, dq)
    torques_only(*blocks)
    tau[:] = perturbation.torques(tau.copy())
    finish_only(*blocks, q, dq, active, log, push)

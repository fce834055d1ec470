"""What DART says, gathered for the checks: states, J_S, finite differences, static and forward dynamics.

Everything here acts on a loaded ``repro.model.robot.Robot`` (its own skeleton, never a
simulation's) through the skeleton's methods, so no dartpy import is needed. World frame, SI
units. DART's equation of motion, with generalized coordinates x = [base (6), q (n)]:

    M(x) x'' + c(x, x') = [0; tau] + sum_j J_j(x)^T F_j,

c = ``getCoriolisAndGravityForces()`` (at x' = 0 the generalized gravity force), J_j the
full-width world point Jacobian of contact point j and F_j the force *on the robot* there. With
repro's convention (f_S = force the robot applies to the ground) F_j = -f_Sj.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from repro.model.robot import N_BASE, Robot
from repro.symbolic.kinematics import base_from_free_joint


def random_state(robot: Robot, rng: np.random.Generator, tilt: float = 0.3) -> np.ndarray:
    """Random generalized positions x: joints uniform within their URDF limits (rad), a base
    rotation vector of norm <= ``tilt`` (rad) and a base position within 1 m of the origin."""
    skel = robot.skel
    x = np.zeros(skel.getNumDofs())
    axis = rng.normal(size=3)
    x[:3] = axis / np.linalg.norm(axis) * rng.uniform(0.0, tilt)
    x[3:6] = rng.uniform(-1.0, 1.0, 3)
    for i in range(N_BASE, skel.getNumDofs()):
        dof = skel.getDof(i)
        lo, hi = max(dof.getPositionLowerLimit(), -np.pi), min(dof.getPositionUpperLimit(), np.pi)
        x[i] = rng.uniform(lo, hi)
    return x


def set_state(robot: Robot, x: np.ndarray, dx: np.ndarray | None = None) -> None:
    robot.skel.setPositions(np.asarray(x, dtype=float))
    robot.skel.setVelocities(np.zeros(len(x)) if dx is None else np.asarray(dx, dtype=float))


def base_pose(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(R, p) of the root link for the symbolic model, from DART's FreeJoint coordinates."""
    return base_from_free_joint(x[:N_BASE])


def contact_feet(robot: Robot, contact_links) -> list:
    by_body = {f.body.getName(): f for f in robot.feet.values()}
    return [by_body[name] for name in contact_links]


def controller_contact_jacobian(robot: Robot, feet) -> np.ndarray:
    """The J_S the controller uses (Robot.points_jacobian), stacked over the feet, 3 alpha x n."""
    return np.vstack([robot.points_jacobian(f.body, f.corners_local) for f in feet])


def contact_points(robot: Robot, feet) -> np.ndarray:
    """World sole corners (alpha x 3, m) from DART."""
    return np.vstack([robot.points_world(f.body, f.corners_local) for f in feet])


def relative_points(robot: Robot, feet, x: np.ndarray) -> np.ndarray:
    """r_S - r_C stacked (3 alpha, m) from DART at positions x."""
    robot.skel.setPositions(x)
    return (contact_points(robot, feet) - robot.com()).ravel()


def central_difference(fun, q: np.ndarray, step: float) -> np.ndarray:
    """d fun / d q by central differences, (fun(q + h e_i) - fun(q - h e_i)) / 2h, column by column."""
    cols = []
    for i in range(len(q)):
        e = np.zeros(len(q))
        e[i] = step
        cols.append((fun(q + e) - fun(q - e)) / (2 * step))
    return np.column_stack(cols)


def dart_jacobian_fd(robot: Robot, feet, x: np.ndarray, step: float) -> np.ndarray:
    """Central differences of DART's r_S - r_C in the joint angles, base fixed (3 alpha x n)."""
    def fun(q):
        xx = x.copy()
        xx[N_BASE:] = q
        return relative_points(robot, feet, xx)

    J = central_difference(fun, x[N_BASE:].copy(), step)
    robot.skel.setPositions(x)
    return J


@dataclass
class StaticTerms:
    """DART's static terms at one configuration (x' = 0)."""

    gravity_forces: np.ndarray  # generalized gravity force c(x, 0), N and N m (6 + n)
    point_jacobians: np.ndarray  # full-width world Jacobians of the contact points, 3 alpha x (6 + n)


def static_terms(robot: Robot, feet, x: np.ndarray) -> StaticTerms:
    set_state(robot, x)
    skel = robot.skel
    J = np.vstack([np.asarray(skel.getLinearJacobian(f.body, c)) for f in feet for c in f.corners_local])
    return StaticTerms(np.asarray(skel.getCoriolisAndGravityForces()).copy(), J)


def apply_contact_forces(robot: Robot, feet, f_S: np.ndarray) -> None:
    """Apply the ground reactions -f_S (alpha x 3, N, world) at the sole corners as external forces."""
    skel = robot.skel
    skel.clearExternalForces()
    forces = np.asarray(f_S, dtype=float).reshape(-1, 4, 3)
    for foot, f_foot in zip(feet, forces):
        for corner, f in zip(foot.corners_local, f_foot):
            foot.body.addExtForce(-f, corner, False, True)


@dataclass
class ForwardResult:
    accelerations: np.ndarray  # x'' (6 + n)
    com_acceleration: np.ndarray  # r_C'' = J_C x'' + dJ_C x' (3, m/s^2)
    mass_matrix: np.ndarray  # M(x), (6 + n) x (6 + n)


def forward_dynamics(robot: Robot, feet, x, dx, tau, f_S) -> ForwardResult:
    """DART's forward dynamics with joint torques tau (n, N m) and reactions -f_S at the corners."""
    skel = robot.skel
    set_state(robot, x, dx)
    skel.setForces(np.concatenate([np.zeros(N_BASE), np.asarray(tau, dtype=float)]))
    apply_contact_forces(robot, feet, f_S)
    skel.computeForwardDynamics()
    xdd = np.asarray(skel.getAccelerations()).copy()
    Jc, dJc = np.asarray(skel.getCOMLinearJacobian()), np.asarray(skel.getCOMLinearJacobianDeriv())
    skel.clearExternalForces()
    skel.setForces(np.zeros(skel.getNumDofs()))
    return ForwardResult(xdd, Jc @ xdd + dJc @ np.asarray(dx, dtype=float), np.asarray(skel.getMassMatrix()).copy())

"""Short runs and posed states for the physical tests of the control terms (tests/test_terms.py).

``simulate`` runs a shipped config through ``repro.run.run_config`` on either loop
(``sim.loop``), with ``--set`` overrides, an optional perturbation of the initial state and
the test-only switch that no config has (eq. 13's gravity term), and returns the trace. Runs
are memoised for the session: the tests of several terms read the same baseline run.
``posed`` steps a posed state for a few hundred milliseconds with the controller (``Controller``,
whose compiled tick both loops run) on DART's kinematics and the Python corner springs, and records
every physics step's corner forces, for the checks that need the simulator's per-corner forces,
which no trace column holds.
"""
from __future__ import annotations

import tempfile
from contextlib import ExitStack, contextmanager
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from repro.config import load_config

CONFIGS = Path(__file__).resolve().parent.parent / "configs"
LOOPS = ("python", "compiled")
YAW_OFFSET = 0.1  # rad, the initial heading error of the "yaw_offset" perturbation
TWIST_RATE = 2.0  # rad/s, peak joint rate of the "twist" perturbation


@contextmanager
def _patched(obj, name: str, value):
    old = getattr(obj, name)
    setattr(obj, name, value)
    try:
        yield
    finally:
        setattr(obj, name, old)


def _yaw_offset(robot) -> None:
    """Turn the whole standing robot by YAW_OFFSET about the vertical through the pelvis (heading reference 0)."""
    q = robot.positions().copy()
    q[2] += YAW_OFFSET  # the FreeJoint's rotation vector, z (the robot stands upright: exactly a yaw)
    robot.skel.setPositions(q)


def _twist(robot) -> None:
    """Joint rates in the legs' internal motion: the soles, the pelvis and the CoM at rest, the legs turning.

    The rates span the null space of the stacked Jacobians of both soles (6 each), the pelvis (6)
    and the CoM (3) over all coordinates: motions no contact force and no CoM or pelvis term of
    the controller can see, only the joint damping of eq. 12 (and the passive contact). A fixed
    combination of that null space, scaled to TWIST_RATE at the fastest joint.
    """
    skel = robot.skel
    J = np.vstack([np.asarray(skel.getWorldJacobian(robot.feet[s].body)) for s in ("left", "right")]
                  + [np.asarray(skel.getWorldJacobian(skel.getBodyNode(0))), np.asarray(skel.getCOMLinearJacobian())])
    null = np.linalg.svd(J)[2][np.linalg.matrix_rank(J):]
    dq = null.T @ np.linspace(1.0, 2.0, len(null))
    skel.setVelocities(robot.velocities() + TWIST_RATE * dq / np.abs(dq).max())


PERTURBATIONS = {"yaw_offset": _yaw_offset, "twist": _twist}


@dataclass
class Run:
    status: str
    trace: pd.DataFrame


_RUNS: dict = {}


def _switches(stack: ExitStack, gravity_compensation: bool, perturb: str | None) -> None:
    import repro.control.custom as custom
    import repro.fast.loop as fast_loop
    import repro.run as runner
    from repro.control.controller import Controller

    if perturb is not None:
        stand = runner.stand

        def perturbed_stand(robot, *args, **kw):
            stand(robot, *args, **kw)
            PERTURBATIONS[perturb](robot)

        stack.enter_context(_patched(runner, "stand", perturbed_stand))
    if not gravity_compensation:  # eq. 13 without M g: f_P = -f_u (test-only; no config switches it)
        class WithoutGravity(Controller):
            def __init__(self, robot, cfg):
                super().__init__(robot, cfg)
                self.fixed[1]["mass"] = 0.0  # par: the mass of eq. 13's M g (feed-forward is off)

        stack.enter_context(_patched(custom, "Controller", WithoutGravity))  # the Python loop's (make_controller)
        stack.enter_context(_patched(fast_loop, "Controller", WithoutGravity))


def pelvis_roll_pitch(d):
    """Roll and pitch (rad) of the pelvis from the trace's base quaternion."""
    w, x, y, z = d[["base_qw", "base_qx", "base_qy", "base_qz"]].to_numpy().T
    return np.arctan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y)), np.arcsin(np.clip(2 * (w * y - z * x), -1, 1))


# push_walking_stepping before outward_schedule_search set its CoM height (0.67 m), its lift (0.01 s) and
# outward_deadbeat: the gait the tests measured on it were measured on
FIG11_BEFORE_OUTWARD = ("scenario.com_height=0.6909", "scenario.stepping.lift_time=0.03",
                        "scenario.stepping.outward_deadbeat=false")
# push_walking_stepping before pelvis_hold_schedule_search (the pelvis hold's damping 100 N m s/rad): the gait the tests
# measured on it were measured on
FIG11_BEFORE_PELVIS_DAMPING = ("controller.pelvis.kd=100", *FIG11_BEFORE_OUTWARD)
# push_walking_stepping as it was shipped before configs/studies/speed_keeping_schedule_search.yaml (and
# unfreeze_schedule_search and pelvis_hold_schedule_search) set its speed memory, speed loop, swing bound, K_PY, sole
# spacing and lateral gain, switched on the ankle bound, the damper's feed-forward on every sole and eq. 24's yaw to
# the pelvis, and raised the pelvis hold's damping: the gait the tests of those departures were measured on (each
# test's own overrides come after these and win)
FIG11_BEFORE_SPEED_KEEPING = (
    "controller.attitude.yaw=world", "controller.damping.ankle_model=0", "controller.damping.ankle_feedforward=swing",
    "controller.ankle_bound.enabled=false", "controller.ankle_bound.damper=0", "controller.yaw.kp=1000",
    "scenario.stepping.step_width=[0.10,0.40]", "scenario.stepping.lateral_gain=0.8",
    "scenario.stepping.speed_memory=0.1", "scenario.stepping.speed_integral=0",
    "scenario.stepping.max_swing_force=500", "scenario.stepping.unfreeze_distance=0", *FIG11_BEFORE_PELVIS_DAMPING)


def simulate(config: str, loop: str, *overrides: str, duration: float, perturb: str | None = None,
             gravity_compensation: bool = True) -> Run:
    """The trace of ``configs/<config>.yaml`` run for ``duration`` s on ``loop`` with ``--set`` ``overrides``."""
    key = (config, loop, overrides, duration, perturb, gravity_compensation)
    if key not in _RUNS:
        from repro.run import run_config

        cfg = load_config(CONFIGS / f"{config}.yaml", [f"duration={duration}", f"sim.loop={loop}", *overrides])
        with tempfile.TemporaryDirectory() as tmp, ExitStack() as stack:
            _switches(stack, gravity_compensation, perturb)
            res = run_config(cfg, Path(tmp) / "run")
            _RUNS[key] = Run(res.status, pd.read_csv(Path(tmp) / "run" / "trace.csv"))
    return _RUNS[key]


@dataclass
class Posed:
    """A posed run: per physics step the time (s) and the simulator's corner forces on the robot and points
    (n x 8 x 3, N and m, zero where a corner is off the ground); per control tick the ``Command``."""

    t: np.ndarray
    forces: np.ndarray
    points: np.ndarray
    commands: list


def posed(config: str, *overrides: str, seconds: float, perturb: str | None = None) -> Posed:
    """Step ``configs/<config>.yaml``'s initial state (``perturb``-ed) for ``seconds`` with the controller."""
    from repro.control.controller import Controller
    from repro.model.pose import stand
    from repro.model.robot import load_robot
    from repro.run import step_counts
    from repro.scenarios import SCENARIOS
    from repro.sim.world import Simulation

    cfg = load_config(CONFIGS / f"{config}.yaml", [f"duration={seconds}", "sim.loop=python", *overrides])
    robot = load_robot(cfg.model)
    sim = Simulation(robot, cfg.sim)
    c = cfg.sim.contact
    stand(robot, cfg.initial.knee, sink=robot.mass * 9.81 / (8 * c.stiffness), com_velocity=cfg.initial.com_velocity,
          feet_y=cfg.initial.feet_y, feet_x=tuple(cfg.initial.feet_x))
    if perturb is not None:
        PERTURBATIONS[perturb](robot)
    scenario = SCENARIOS[cfg.scenario.type](cfg, robot)
    scenario.start()
    ctrl = Controller(robot, cfg.controller)
    n_steps, ctrl_every, _, _ = step_counts(cfg)
    ts, forces, points, commands = [], [], [], []
    cmd = None
    for k in range(n_steps):
        t = k * cfg.sim.physics_step
        contact = sim.contact.evaluate()
        if k % ctrl_every == 0:
            sensed = {"left": bool(contact.active[:4].any()), "right": bool(contact.active[4:8].any())}
            refs = scenario.references(t, sensed, cmd)
            cmd = ctrl.compute(refs)
            sim.tau = cmd.tau
            commands.append(cmd)
        sim.contact.apply(contact)
        sim.push = scenario.push(t)
        sim.step_dynamics()
        ts.append(t)
        forces.append(np.where(contact.active[:, None], contact.forces, 0.0))
        points.append(contact.points)
    return Posed(np.array(ts), np.array(forces), np.array(points), commands)

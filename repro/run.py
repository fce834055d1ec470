"""Run one config: build robot, world, controller and scenario, step, log, detect falls, write.

``run_config`` is the library function behind ``repro run``. Output (shared/CONTRACT.md):
``OUT/trace.csv`` and ``OUT/meta.json``, both written even after a fall.
"""
from __future__ import annotations

import hashlib
import json
import platform
import subprocess
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

import repro
from repro.config import Config
from repro.control.custom import PAPER, make_controller
from repro.control.distribution import COMMAND_COLUMNS, command_values
from repro.control import qp as qp_trace
from repro.sim import energy
from repro.interrupt import STOP, stop_on_signals
from repro.loops import (FALL_BODIES, FALL_CLEARANCE, FALL_HEIGHT_RATIO, LoopResult, controller_failed,  # noqa: F401
                         fall_reason, non_finite, step_counts, stopped)
from repro.model.pose import stand
from repro.model.robot import SIDES, load_robot
from repro.rendered import sources_digest
from repro.scenarios import SCENARIOS
from repro.sim.contact import rest_penetration
from repro.sim.dart_contact import REST_PENETRATION
from repro.sim.perturb import Perturbation
from repro.sim.world import Simulation
from repro import trace_row
from repro.traces import trace_columns, write_run

REPO_ROOT = Path(__file__).resolve().parent.parent


@dataclass
class RunResult:
    status: str  # ok | fell | diverged | error | interrupted
    t_end: float
    fall_reason: str | None
    out: Path
    meta: dict


def config_hash(cfg: Config) -> str:
    return hashlib.sha256(json.dumps(cfg.model_dump(mode="json"), sort_keys=True).encode()).hexdigest()


def _git_commit() -> str | None:
    try:
        out = subprocess.run(["git", "rev-parse", "HEAD"], cwd=REPO_ROOT, capture_output=True, text=True, timeout=5)
        return out.stdout.strip() or None
    except (OSError, subprocess.SubprocessError):
        return None


def _versions() -> dict:
    import dartpy
    return {"python": platform.python_version(), "dartpy": getattr(dartpy, "__version__", "?"),
            "numpy": np.__version__, "repro": repro.__version__}


class Logger:
    """Collects one row per log period (``repro.trace_row``, as the compiled loop); ground force and push are
    averaged over the period."""

    def __init__(self, robot, scenario):
        self.robot, self.scenario = robot, scenario
        cfg = scenario.cfg
        self.columns = trace_columns(robot.joint_names, list(qp_trace.TRACE_COLUMNS) + COMMAND_COLUMNS + energy.COLUMNS
                                     + list(scenario.extra_columns))
        self.rows: list[np.ndarray] = []
        self.acc = np.zeros(trace_row.ACC_SIZE)  # sums since the last row: ground force, push (N), steps
        feet = [robot.feet[s] for s in SIDES]
        # the bodies row_fill reads, in its T: the pelvis (index 0), the HAT (1), the soles (2, 3)
        self.bodies = [robot.skel.getBodyNode(n) for n in ("pelvis", "hat")] + [f.body for f in feet]
        self.T = np.zeros((len(self.bodies), 4, 4))
        self.feet = np.arange(2, 2 + len(feet), dtype=np.int64)
        self.centres = np.array([f.centre_local for f in feet])
        self.n_corners = len(feet[0].corners_local)
        self.mu, self.log_timing = cfg.sim.contact.friction, cfg.controller.qp.log_timing
        self.kinematic = np.zeros(trace_row.ROW_FIXED + 3 * robot.n_joints)

    def accumulate(self, contact, push) -> None:
        self.acc[:3] += contact.forces.sum(axis=0)
        self.acc[3:6] += push
        self.acc[6] += 1.0

    def row(self, t, refs, cmd, contact, tau, energy_values) -> None:
        r = self.robot
        for i, body in enumerate(self.bodies):
            self.T[i] = body.getTransform().matrix()
        f_S = np.ascontiguousarray(cmd.f_S, dtype=float).reshape(-1, 3)
        trace_row.row_fill(self.kinematic, self.T, r.com(), r.com_velocity(), r.positions(), r.velocities(),
                           np.asarray(tau, dtype=float), contact.forces, contact.points, contact.active, self.acc,
                           np.asarray(cmd.zmp_des, dtype=float), f_S, len(f_S), self.mu, self.feet, self.centres, 1,
                           self.n_corners)
        self.rows.append(trace_row.assemble(t, self.kinematic, refs, self.scenario.swing_target(),
                                            qp_trace.qp_columns(getattr(cmd, "qp", None), self.log_timing),
                                            command_values(cmd.f_S, cmd.support_points), energy_values,
                                            self.scenario.extra_values()))


def _fallen(robot, com0_z: float) -> str | None:
    bodies = ((name, robot.skel.getBodyNode(name)) for name in FALL_BODIES)
    heights = ((name, b.getWorldTransform().translation()[2]) for name, b in bodies if b is not None)
    return fall_reason(robot.com(), com0_z, heights, robot.velocities())


def python_loop(cfg: Config, robot, sim: Simulation, controller, scenario, progress=None,
                perturbation: Perturbation | None = None) -> LoopResult:
    """The reference loop: the controller of ``repro.control``, the contact of ``repro.sim``, DART stepping.

    ``perturbation`` (repro.sim.perturb): the controller's sensing before each tick, the applied torques after it.
    """
    perturbation = perturbation or Perturbation(cfg, robot)
    logger = Logger(robot, scenario)
    book = energy.EnergyBook(robot, cfg.sim.physics_step, sim.contact)
    dt = cfg.sim.physics_step
    n_steps, ctrl_every, log_every, prog_every = step_counts(cfg)
    com0_z = float(robot.com()[2])
    timing = {"controller_s": 0.0, "contact_s": 0.0, "physics_s": 0.0}
    status, reason, t = "ok", None, 0.0
    error = None
    refs = cmd = None
    contact = sim.contact.evaluate()
    for k in range(n_steps + 1):
        t = k * dt
        if k % ctrl_every == 0:
            if STOP.requested:
                status, reason = stopped(t)
                break
            t0 = time.perf_counter()
            sensed = {"left": bool(contact.active[:4].any()), "right": bool(contact.active[4:8].any())}
            refs = scenario.references(t, sensed, cmd)
            perturbation.sense()
            try:
                cmd = controller.compute(refs)
            except np.linalg.LinAlgError as exc:  # e.g. a support polygon degenerated to a line
                status, reason = "diverged", f"diverged: controller failed ({exc})"
                break
            except Exception as exc:  # the controller's own failure: said, with the trace so far
                status, reason, error = controller_failed(t, exc)
                break
            reason = non_finite(t, joint_torques=cmd.tau)
            if reason is not None:
                status = "diverged"
                break
            sim.tau = perturbation.torques(cmd.tau)
            timing["controller_s"] += time.perf_counter() - t0
        if k % log_every == 0:
            logger.row(t, refs, cmd, contact, sim.tau, book.values())
            reason = (non_finite(t, contact_forces=contact.forces, state=robot.positions(), velocities=robot.velocities())
                      or _fallen(robot, com0_z) or sim.fall_reason())
            if reason is not None:
                status = "diverged" if reason.startswith("diverged") else "fell"
                break
        if k == n_steps:
            break
        if progress is not None and k % prog_every == 0:
            progress(t, cfg.duration)
        sim.push = scenario.push(t)
        t0 = time.perf_counter()
        contact = sim.contact.evaluate()
        sim.contact.apply(contact)
        t1 = time.perf_counter()
        book.step(contact, sim.tau, sim.push)  # energy bookkeeping, outside the timed parts
        t1b = time.perf_counter()
        sim.step_dynamics()
        t2 = time.perf_counter()
        timing["contact_s"] += t1 - t0
        timing["physics_s"] += t2 - t1b
        logger.accumulate(contact, sim.push)
    return LoopResult(status, reason, t, logger.columns, logger.rows, timing, error)


def run_config(cfg: Config, out: Path, progress=None, controller: str | None = None) -> RunResult:
    """Simulate ``cfg`` and write ``out/trace.csv`` and ``out/meta.json``.

    ``progress`` is an optional callable ``progress(t, duration)`` called about 100 times.
    ``controller``: ``MODULE:NAME`` of another controller's factory (``repro.control.custom``);
    None runs the paper's. ``sim.loop: compiled`` runs the paper's controller in
    ``repro.fast.loop`` instead of ``python_loop`` (``load_config`` refuses the configs it does not
    support); another controller always runs in ``python_loop``. ``meta.json``'s ``loop`` says which ran.
    """
    out = Path(out)
    wall0 = time.perf_counter()
    robot = load_robot(cfg.model)
    sim = Simulation(robot, cfg.sim)
    perturbation = Perturbation(cfg, robot)  # the payload on the simulated robot, before its pose
    c = cfg.sim.contact
    sink = REST_PENETRATION if c.model == "dart" else rest_penetration(robot.mass, c)  # m, static sole sink
    stand(robot, cfg.initial.knee, sink=sink, com_velocity=cfg.initial.com_velocity,
          feet_y=cfg.initial.feet_y, feet_x=tuple(cfg.initial.feet_x))
    spec = controller or PAPER
    compiled = cfg.sim.loop == "compiled" and spec == PAPER  # another controller runs in the Python loop
    controller = None if compiled else make_controller(perturbation.view or robot, cfg, spec)
    scenario = SCENARIOS[cfg.scenario.type](cfg, robot)
    scenario.start()
    with stop_on_signals():  # SIGINT, SIGTERM: the loop stops at its next control tick, the trace so far is written
        if compiled:
            from repro.fast.loop import compiled_loop
            res = compiled_loop(cfg, robot, sim, scenario, progress, perturbation)
        else:
            res = python_loop(cfg, robot, sim, controller, scenario, progress, perturbation)
    if res.status == "error":
        res.reason = f"error: controller {spec} raised {res.error} at t = {res.t:.4f} s"
    wall = time.perf_counter() - wall0
    if progress is not None:
        progress(res.t, cfg.duration)
    n_steps, ctrl_every, log_every, _ = step_counts(cfg)
    dt = cfg.sim.physics_step
    meta = {
        "status": res.status, "t_end": round(res.t, 9), "total_mass": robot.mass, "fall_reason": res.reason,
        "config": cfg.model_dump(mode="json"), "config_sha256": config_hash(cfg), "controller": spec,
        "model": {"path": str(robot.path.resolve().relative_to(REPO_ROOT)) if robot.path.resolve().is_relative_to(REPO_ROOT) else str(robot.path), "sha256": robot.sha256()},
        "loop": "compiled" if compiled else "python", "control_period": ctrl_every * dt, "physics_step": dt, "log_period": log_every * dt,
        "logging": "one row per log_period; grf_* and push_* are means over the physics steps since the previous row",
        "versions": _versions(), "git_commit": _git_commit(), "source_sha256": sources_digest(),
        **perturbation.meta(), "wall_time_s": round(wall, 3), "timing_s": {k: round(v, 3) for k, v in res.timing.items()},
    }
    if res.error is not None:
        meta["error"] = res.error
    write_run(out, res.columns, np.array(res.rows), meta)
    return RunResult(res.status, res.t, res.reason, out, meta)

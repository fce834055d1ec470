"""``repro bench``: how fast a run is, measured against DART's own step (issue 9).

Five figures, each the median of ``repeats`` measurements made in this one process:

``bare_step_us``
    one ``world.step()`` of the bench config's robot standing (its initial pose), its corner-spring
    forces and joint torques already applied: DART alone. The state is restored before each
    step (untimed) so that every step is the same standing step. ``configs.NAME.bare_step_us``
    is the same for each config's own world (its model, its contact model: DART's constraint
    contact for squat_full_body, whose step solves the contacts), beside that config's
    ``closed_loop_step_us`` and their ratio ``ratio_closed_to_bare``.
``bare_contact_step_us``
    the same standing step of the same world with its own contact model (issue 21's denominator,
    "the bare DART step of the same world, with its own contact model"): for the corner springs,
    which are computed outside DART, q and dq read, the compiled contact step (kinematics, springs,
    J^T [M; F], energy book), ``setForces`` and ``world.step()``; for DART's constraint contact,
    whose solve is inside its step, ``bare_step_us``. Beside it ``ratio_closed_to_bare_contact``.
``closed_loop_step_us``
    controller + contact + step per physics step, as ``repro run`` does them: from the
    ``timing_s`` of a real run of the bench config (controller time spread over the physics
    steps of its control period). Logging and fall checks are not included.
``controller_tick_us``
    one control tick of that run (references + ``Controller.compute``; under ``sim.loop:
    compiled``, where one compiled call per step does the controller with the contact, the
    references plus the extra time of a control step over a plain one, ``repro.fast.loop``).
``realtime_factor``
    simulated seconds per wall second of ``run_config`` (robot loading through the last step,
    ``meta.json``'s ``wall_time_s``; writing the files excluded), for each ``configs/*.yaml``
    shortened to ``duration`` s, after one untimed 5 ms run of it (``warm_up_s``: the compiled
    loop's code is loaded once per process). ``realtime_factor_cpu`` divides by this process's
    CPU time instead (loading to written files), which moves less with the load of a shared machine.

On a machine shared with other work the figures rise with its load; ``machine`` in the result
records the load average before and after, and ``machine.empty_interval_us`` the machine's own
timing tail: an empty interval timed many times (wall and thread CPU clock). Its maximum is the
floor under any measured maximum (a per-tick solve time, say): on the project machine it is
100-400 us wall and about 160 us CPU (docs/qp.md). ``qp_step_us`` times the QP step per tick
over identical runs, whose per-tick minimum leaves those pauses out (``qp_step_us``'s docstring).
See docs/performance.md for measured values.
"""
from __future__ import annotations

import json
import os
import platform
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np

import repro
from repro.config import load_config
from repro.run import REPO_ROOT, run_config

CONFIG_DIR = REPO_ROOT / "configs"
BENCH_CONFIG = CONFIG_DIR / "squat.yaml"
KEYS = ("bare_step_us", "closed_loop_step_us", "controller_tick_us", "realtime_factor")


def _standing(config: Path):
    """(cfg, robot, sim) of ``config``: its model in its world, standing in its initial pose as ``repro.run`` puts it
    (``stand`` with its sink and sole offsets)."""
    from repro.model.pose import stand
    from repro.model.robot import load_robot
    from repro.sim.dart_contact import REST_PENETRATION
    from repro.sim.world import Simulation

    cfg = load_config(config)
    robot = load_robot(cfg.model)
    sim = Simulation(robot, cfg.sim)
    c = cfg.sim.contact
    sink = REST_PENETRATION if c.model == "dart" else robot.mass * 9.81 / (8 * c.stiffness)  # as repro.run
    stand(robot, cfg.initial.knee, sink=sink, feet_y=cfg.initial.feet_y, feet_x=tuple(cfg.initial.feet_x))
    return cfg, robot, sim


def _mean_us(restore, step, steps: int, repeats: int) -> list[float]:
    """Per repeat, the mean wall time (us) of ``steps`` calls of ``step()``, each after an untimed ``restore()``."""
    clock = time.perf_counter
    out = []
    for _ in range(repeats):
        total = 0.0
        for _ in range(steps):
            restore()
            t0 = clock()
            step()
            total += clock() - t0
        out.append(total / steps * 1e6)
    return out


def bare_step_us(config: Path = BENCH_CONFIG, steps: int = 1000, repeats: int = 5) -> list[float]:
    """Per repeat, the mean time (us) of ``steps`` calls of ``world.step()`` alone.

    Model and contact model from ``config``; the robot stands in its initial pose (``_standing``) with the contact
    forces of that pose applied (evaluated before each step, untimed, as in a run; DART's contact solves them inside
    the step) and zero joint torques.
    """
    _, robot, sim = _standing(config)
    skel = robot.skel
    q0, dq0 = np.asarray(skel.getPositions()).copy(), np.asarray(skel.getVelocities()).copy()
    zero = np.zeros(skel.getNumDofs())

    def restore():
        skel.setPositions(q0)
        skel.setVelocities(dq0)
        sim.contact.apply(sim.contact.evaluate())  # as in a run, DART's kinematics is up to date
        skel.setForces(zero)

    return _mean_us(restore, sim.world.step, steps, repeats)


def bare_contact_step_us(config: Path = BENCH_CONFIG, steps: int = 1000, repeats: int = 5) -> list[float]:
    """Per repeat, the mean time (us) of one physics step of ``config``'s world with its own contact model and
    zero joint torques, as the compiled loop makes a plain (not control, not log) step: q and dq read from DART,
    the compiled step (``repro.fast.loop.step``: the kinematics, the corner springs and their generalized forces
    J^T [M; F], the energy book), ``setForces`` and ``world.step()``.

    The robot stands in its initial pose, as in ``bare_step_us``; the state (DART's and the springs' anchors) is
    restored before each step, untimed. Under DART's constraint contact the contact model is inside
    ``world.step()``: that is ``bare_step_us`` (``run_bench`` uses its measurement for both).
    """
    if load_config(config).sim.contact.model == "dart":
        return bare_step_us(config, steps, repeats)
    from repro.fast.loop import buffers, step

    cfg, robot, sim = _standing(config)
    skel, world = robot.skel, sim.world
    bufs = buffers(cfg, robot, sim)
    bufs.fb.limit[:] = np.inf
    blocks, active, gen, no_push = bufs.blocks, bufs.active, bufs.fb.gen, np.zeros(3)
    q0, dq0 = np.asarray(skel.getPositions()).copy(), np.asarray(skel.getVelocities()).copy()
    step(*blocks, q0.copy(), dq0.copy(), active, False, True, no_push)  # the contact state of the pose, as a run's first
    data0, active0 = bufs.fb.data.copy(), active.copy()

    def restore():
        skel.setPositions(q0)
        skel.setVelocities(dq0)
        bufs.fb.data[:] = data0
        active[:] = active0

    def contact_step():
        q, dq = np.asarray(skel.getPositions()), np.asarray(skel.getVelocities())
        step(*blocks, q, dq, active, False, False, no_push)
        skel.setForces(gen)
        world.step()

    return _mean_us(restore, contact_step, steps, repeats)


def empty_interval_us(samples: int = 200_000, spike_us: float = 50.0) -> dict:
    """The machine's timing tail: an empty interval timed ``samples`` times, per clock (us).

    For ``wall`` (``perf_counter_ns``) and ``cpu`` (``thread_time_ns``, this thread's CPU time):
    median, 99.9th percentile and maximum of the interval, and how many intervals per second of
    timing exceed ``spike_us`` (time the machine took from the thread). Nothing is computed
    inside the interval, so whatever it shows is added on top of any timed work.
    """
    out = {}
    for name, clock in (("wall", time.perf_counter_ns), ("cpu", time.thread_time_ns)):
        ts = np.empty(samples)
        w0 = time.perf_counter()
        for i in range(samples):
            t0 = clock()
            ts[i] = clock() - t0
        span = time.perf_counter() - w0
        ts *= 1e-3
        out[name] = {"median": float(np.median(ts)), "p99_9": float(np.percentile(ts, 99.9)), "max": float(ts.max()),
                     "spikes_per_s": float((ts > spike_us).sum() / span)}
    out["spike_threshold_us"] = spike_us
    return out


def timed_run(config: Path, duration: float) -> dict:
    """One ``run_config`` of ``config`` shortened to ``duration`` s; its timing per step."""
    cfg = load_config(config, [f"duration={duration!r}"])
    with tempfile.TemporaryDirectory(prefix="repro-bench-") as tmp:
        cpu0 = time.process_time()
        res = run_config(cfg, Path(tmp))
        cpu = time.process_time() - cpu0
    meta = res.meta
    dt, period = meta["physics_step"], meta["control_period"]
    steps = max(1, int(round(res.t_end / dt)))
    ticks = steps // int(round(period / dt)) + 1
    tim = meta["timing_s"]
    loop_s = tim["controller_s"] + tim["contact_s"] + tim["physics_s"]
    return {
        "status": res.status, "t_end": res.t_end, "wall_s": meta["wall_time_s"], "loop": cfg.sim.loop,
        "realtime_factor": res.t_end / meta["wall_time_s"] if meta["wall_time_s"] > 0 else float("nan"),
        "realtime_factor_cpu": res.t_end / cpu if cpu > 0 else float("nan"),  # per CPU second of this process
        "physics_step": dt, "control_period": period,
        "closed_loop_step_us": loop_s / steps * 1e6,
        "controller_tick_us": tim["controller_s"] / ticks * 1e6,
        "contact_step_us": tim["contact_s"] / steps * 1e6,
        "physics_step_us": tim["physics_s"] / steps * 1e6,
        "other_step_us": (meta["wall_time_s"] - loop_s) / steps * 1e6,  # logging, fall checks, setup
    }


def warm_up_s(config: Path) -> float:
    """Wall time (s) of one 5 ms run of ``config``, untimed otherwise: the one-off costs before its timed runs.

    Under ``sim.loop: compiled`` the first run in a process loads the compiled code from numba's
    cache (0.2-0.4 s), or compiles it when there is none (10-40 s, once per checkout and source
    change); the real-time factors are of the runs after it.
    """
    t0 = time.perf_counter()
    timed_run(config, 0.005)
    return time.perf_counter() - t0


QP_CASES = (
    ("stand_push both feet, 150 N at 90 deg", "stand_push.yaml",
     ["duration=4.5", "scenario.push_start=2.5", "scenario.support=both", "scenario.push_force=150",
      "scenario.push_direction=90"]),
    ("stand_push left foot, 150 N at 225 deg", "stand_push.yaml",
     ["duration=4.5", "scenario.push_start=2.5", "scenario.support=left", "scenario.push_force=150",
      "scenario.push_direction=225"]),
    ("stand_push left foot, 400 N at 0 deg", "stand_push.yaml",
     ["duration=4.5", "scenario.push_start=2.5", "scenario.support=left", "scenario.push_force=400",
      "scenario.push_direction=0"]),
    ("push_walking", "push_walking.yaml", []),
)
"""The runs whose QP step is timed (``qp_step_us``): the three stand_push runs of docs/qp.md and
the shipped push_walking (to its fall), each with ``controller.distribution=qp``."""


def _stats(x: np.ndarray) -> dict:
    if not len(x):
        return {"median": float("nan"), "p99": float("nan"), "max": float("nan")}
    return {"median": float(np.median(x)), "p99": float(np.percentile(x, 99)), "max": float(x.max())}


def qp_step_us(runs: int = 3, cases=QP_CASES, duration: float | None = None) -> dict:
    """The QP step's wall time per control tick (us), per case: as measured, and its minimum over runs.

    Each case is run ``runs`` times with ``controller.distribution=qp``, its timing logged on
    every tick (``controller.qp.log_timing``, ``sim.log_period`` = the control period). A run is
    deterministic, so tick k of every run solves the same problem from the same warm start, in
    the same closed loop (checked: the traces agree in every column but the timing ones, else
    RuntimeError). The machine pauses whatever runs for 50-400 us about 100 times a second
    (``machine.empty_interval_us``); the minimum over runs of one tick's time is that tick's own
    cost with a pause only if every run was paused there. ``solved`` are the ticks where daqp
    ran (the paper's forces were infeasible); ``budget_us`` is 20 % of the control period
    (issue 10). ``duration`` (s) shortens every case (tests).
    """
    import pandas as pd

    out = {"runs": runs, "cases": {}}
    worst, budgets = [], []
    for label, name, overrides in cases:
        path = CONFIG_DIR / name if not Path(name).is_absolute() else Path(name)
        base = load_config(path, list(overrides))
        sets = list(overrides) + ["controller.distribution=qp", "controller.qp.log_timing=true",
                                  f"sim.log_period={base.sim.control_period!r}"]
        if duration is not None:
            sets.append(f"duration={duration!r}")
        cfg = load_config(path, sets)
        walls, solved, reference = [], None, None
        for _ in range(runs):
            with tempfile.TemporaryDirectory(prefix="repro-bench-qp-") as tmp:
                run_config(cfg, Path(tmp))
                tr = pd.read_csv(Path(tmp) / "trace.csv")
            timing = tr[["qp_wall_us", "qp_solver_us"]].to_numpy()
            rest = tr.drop(columns=["qp_wall_us", "qp_cpu_us", "qp_solver_us"])
            if reference is None:
                reference, solved = rest, timing[:, 1] > 0
            elif not rest.equals(reference):  # a determinism bug, not bad input
                raise RuntimeError(f"{path}: two runs of {label!r} differ; the per-tick minimum needs identical runs")
            walls.append(timing[:, 0])
        W = np.vstack(walls)
        low = W.min(axis=0)
        budget = 0.2 * cfg.sim.control_period * 1e6
        case = {"config": name, "overrides": list(overrides), "ticks": int(W.shape[1]), "solved_ticks": int(solved.sum()),
                "levels": {str(int(k)): int(v) for k, v in tr["qp_fallback"].value_counts().sort_index().items()},
                "budget_us": budget,
                "measured_solved": [_stats(w[solved]) for w in W],
                "measured_all_max": [float(w.max()) for w in W],
                "min_over_runs_solved": _stats(low[solved]),
                "min_over_runs_all_max": float(low.max())}
        out["cases"][label] = case
        worst.append(case["min_over_runs_all_max"])
        budgets.append(budget)
    out["budget_us"] = min(budgets) if budgets else float("nan")
    out["max_us"] = max(worst) if worst else float("nan")
    out["within_budget"] = bool(worst) and out["max_us"] <= out["budget_us"]
    return out


def _median_of(runs: list[dict]) -> dict:
    out = dict(runs[-1])
    for k, v in runs[0].items():
        if isinstance(v, float) and k not in ("t_end", "physics_step", "control_period"):
            out[k] = statistics.median(r[k] for r in runs)
    out["repeats"] = len(runs)
    return out


def config_paths(only: list[str] | None = None) -> list[Path]:
    """The figure configs (``configs/*.yaml``), or the named ones."""
    paths = sorted(CONFIG_DIR.glob("*.yaml"))
    if only:
        known = {p.stem: p for p in paths}
        missing = [n for n in only if n not in known]
        if missing:
            from repro.errors import ConfigError
            raise ConfigError(f"repro bench --only {', '.join(missing)}: no such config (known: {', '.join(known)})")
        paths = [known[n] for n in only]
    return paths


def run_bench(steps: int = 1000, repeats: int = 3, duration: float = 2.0, only: list[str] | None = None,
              config: Path = BENCH_CONFIG, tail_samples: int = 200_000, qp_runs: int = 3,
              qp_duration: float | None = None) -> dict:
    """All figures of the module docstring, as a JSON-ready dict (``KEYS`` plus details).

    ``qp_runs`` runs of each of ``QP_CASES`` time the QP step (``qp_step_us``; 0 leaves it out),
    each case shortened to ``qp_duration`` s if given.
    """
    paths = config_paths(only)
    load0 = os.getloadavg()[0] if hasattr(os, "getloadavg") else None
    tail = empty_interval_us(tail_samples)
    bare = bare_step_us(config, steps, repeats)
    bare_c = bare if load_config(config).sim.contact.model == "dart" else bare_contact_step_us(config, steps, repeats)
    warm = {path.stem: warm_up_s(path) for path in dict.fromkeys([Path(config), *paths])}
    loop = [timed_run(config, duration) for _ in range(repeats)]
    bench = _median_of(loop)
    per_config = {}
    for path in paths:
        runs = loop if path.resolve() == Path(config).resolve() else [timed_run(path, duration) for _ in range(repeats)]
        own = bare if path.resolve() == Path(config).resolve() else bare_step_us(path, steps, repeats)
        own_c = (bare_c if path.resolve() == Path(config).resolve() else own
                 if load_config(path).sim.contact.model == "dart" else bare_contact_step_us(path, steps, repeats))
        r = _median_of(runs)
        per_config[path.stem] = r | {"warm_up_s": warm[path.stem], "bare_step_us": statistics.median(own),
                                     "ratio_closed_to_bare": r["closed_loop_step_us"] / statistics.median(own),
                                     "bare_contact_step_us": statistics.median(own_c),
                                     "ratio_closed_to_bare_contact": r["closed_loop_step_us"] / statistics.median(own_c)}
    b, b_c = statistics.median(bare), statistics.median(bare_c)
    qp = qp_step_us(qp_runs, duration=qp_duration) if qp_runs > 0 else None
    return {
        "qp_step_us": qp,
        "bare_step_us": b,
        "closed_loop_step_us": bench["closed_loop_step_us"],
        "controller_tick_us": bench["controller_tick_us"],
        "realtime_factor": {name: r["realtime_factor"] for name, r in per_config.items()},
        "realtime_factor_cpu": {name: r["realtime_factor_cpu"] for name, r in per_config.items()},
        "ratio_closed_to_bare": bench["closed_loop_step_us"] / b,
        "bare_contact_step_us": b_c,
        "ratio_closed_to_bare_contact": bench["closed_loop_step_us"] / b_c,
        "contact_step_us": bench["contact_step_us"],
        "physics_step_us": bench["physics_step_us"],
        "bench_loop": bench["loop"],  # the loop the bench config ran in (it may not be among ``only``)
        "bench_config": str(Path(config).resolve().relative_to(REPO_ROOT)) if Path(config).resolve().is_relative_to(REPO_ROOT) else str(config),
        "settings": {"steps": steps, "repeats": repeats, "duration_s": duration,
                     "physics_step_s": bench["physics_step"], "control_period_s": bench["control_period"]},
        "samples": {"bare_step_us": bare, "bare_contact_step_us": bare_c, "closed_loop_step_us": [r["closed_loop_step_us"] for r in loop]},
        "configs": per_config,
        "machine": {"cpus": os.cpu_count(), "python": platform.python_version(), "load_avg_1min_before": load0,
                    "kernels": repro.kernels(),
                    "empty_interval_us": tail,
                    "load_avg_1min_after": os.getloadavg()[0] if hasattr(os, "getloadavg") else None},
    }


def format_table(result: dict) -> str:
    """The result as a plain-text table (the stdout of ``repro bench``)."""
    s = result["settings"]
    compiled = result.get("bench_loop", result["configs"].get(Path(result["bench_config"]).stem, {}).get("loop")) == "compiled"
    lines = [
        f"repro bench: {result['bench_config']} ({'compiled' if compiled else 'Python'} loop), physics step {s['physics_step_s'] * 1e3:g} ms, control period "
        f"{s['control_period_s'] * 1e3:g} ms; median of {s['repeats']}",
        f"  {'bare_step_us':22s} {result['bare_step_us']:9.1f}   world.step() alone, standing, forces applied",
        f"  {'bare_contact_step_us':22s} {result['bare_contact_step_us']:9.1f}   the same with its own contact model "
        "(q, dq, the compiled contact step, setForces, world.step())",
        f"  {'closed_loop_step_us':22s} {result['closed_loop_step_us']:9.1f}   controller (amortised) + contact + step "
        f"= {result['ratio_closed_to_bare']:.1f} x bare, {result['ratio_closed_to_bare_contact']:.1f} x bare with contact",
        f"  {'  contact_step_us':22s} {result['contact_step_us']:9.1f}   "
        + ("compiled: kinematics, corner springs, energy book" if compiled else "corner springs: evaluate + apply"),
        f"  {'  physics_step_us':22s} {result['physics_step_us']:9.1f}   push, torques, world.step()",
        f"  {'controller_tick_us':22s} {result['controller_tick_us']:9.1f}   references + "
        + ("the compiled tick (estimated: control steps less plain steps)" if compiled else "Controller.compute") + ", per tick",
        f"realtime_factor (simulated s per wall s, {s['duration_s']:g} s runs):",
    ]
    for name, r in result["configs"].items():
        lines.append(f"  {name:22s} {r['realtime_factor']:9.2f}   ({r['realtime_factor_cpu']:.2f} per CPU s) {r['status']}, {r['loop']} loop, control {r['controller_tick_us']:.0f} us/tick, "
                     f"contact {r['contact_step_us']:.0f} + physics {r['physics_step_us']:.0f} + other {r['other_step_us']:.0f} us/step; "
                     f"closed loop {r['closed_loop_step_us']:.0f} us = {r['ratio_closed_to_bare']:.1f} x its bare step {r['bare_step_us']:.0f} us, "
                     f"{r['ratio_closed_to_bare_contact']:.1f} x with its contact model {r['bare_contact_step_us']:.0f} us")
    qp = result.get("qp_step_us")
    if qp:
        lines.append(f"QP step per control tick, wall (us), controller.distribution=qp; the minimum over "
                     f"{qp['runs']} identical runs, and as measured in each run; budget {qp['budget_us']:.0f} us (20 % of the control period):")
        for label, c in qp["cases"].items():
            low = c["min_over_runs_solved"]
            lines.append(f"  {label:40s} {c['solved_ticks']:5d} of {c['ticks']} ticks solved: min over runs median {low['median']:5.1f}, "
                         f"p99 {low['p99']:5.1f}, max {c['min_over_runs_all_max']:5.1f}; measured max "
                         + ", ".join(f"{m:.0f}" for m in c["measured_all_max"]))
        lines.append(f"  {'qp max (min over runs)':40s} {qp['max_us']:.1f} us: "
                     + ("within" if qp["within_budget"] else "over") + " the budget")
    m = result["machine"]
    if m["load_avg_1min_before"] is not None:
        lines.append(f"machine: {m['cpus']} cpus, load average {m['load_avg_1min_before']:.2f} before, {m['load_avg_1min_after']:.2f} after")
    k = m.get("kernels")
    if k:
        lines.append(f"  {k['cpu'] or 'cpu'}: numpy's kernels {', '.join(k['numpy_dispatch']) or 'baseline'}, "
                     f"OpenBLAS {k['openblas_core']} (repro/__init__.py)")
    e = m["empty_interval_us"]
    for name in ("wall", "cpu"):
        lines.append(f"  empty timed interval, {name:4s} clock: median {e[name]['median']:.2f}, p99.9 {e[name]['p99_9']:.1f}, "
                     f"max {e[name]['max']:.0f} us; {e[name]['spikes_per_s']:.0f} per s above {e['spike_threshold_us']:g} us")
    return "\n".join(lines)


def write_json(result: dict, path: Path) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(result, indent=2, sort_keys=True) + "\n")

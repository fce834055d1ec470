"""Sign mutations: negate each control term in turn, in the one kernel that computes it, and run its physical tests.

``make mutations`` (``python -m repro.mutations``). For each entry of ``MUTANTS`` (a term, the
loops it serves, the file, an exact text and its negation), in a temporary copy of the repository
(``repro/``, ``tests/``, ``configs/``, ``pyproject.toml``; the working tree is never edited) the
text is replaced, asserting that it occurs exactly once so that a refactor fails here loudly
instead of testing an unmutated program; then pytest runs that term's tests of
``tests/test_terms.py`` (``-k``, ``-x``: on both loops for a kernel, which both run) with
``PYTHONPATH`` and ``NUMBA_CACHE_DIR`` pointing into the copy. A mutant is caught when a test
fails. Two copies ("slots") run side by side; each first runs the unmutated tests (they must
pass, and they warm the slot's numba cache). For a mutant of a kernel module (``KERNELS``) the
cache entries of every kernel module and of the compiled loop's functions that call the tick are
deleted (``STALE``), since numba's cache does not see changes in a callee's file. Prints a table
and, last, ``sign mutations caught: K/N``; exits 0 only when K = N.
"""
from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from queue import Queue

ROOT = Path(__file__).resolve().parent.parent
COPIED = ("repro", "tests", "configs", "pyproject.toml")
TESTS = "tests/test_terms.py"
ATTITUDE_TESTS = "tests/test_attitude.py"  # the pelvis hold's sole bound and its excess, the ankle bound, run on the robot
# the modules holding the controller's kernels (repro.jit); a mutant of one drops the numba cache entries of them all
# and of repro/fast/loop.py's and perturbed.py's functions that inline the tick
KERNEL_MODULES = ("attitude", "controller", "distribution", "gaf", "rotations", "support", "swing", "torque", "yaw")
KERNELS = tuple(f"repro/control/{m}.py" for m in KERNEL_MODULES)
STALE = re.compile(rf"^(({'|'.join(KERNEL_MODULES)})\.|loop\.(_forces|_torques|step|step_forces|step_torques)-|perturbed\.)")


@dataclass(frozen=True)
class Mutant:
    term: str  # the paper's equation (or departure)
    loop: str  # both (a kernel both loops run) | python (code in Python that serves both loops)
    path: str  # file in the repository
    old: str  # exact text, occurring once
    new: str  # the same with the term's sign negated
    tests: str  # pytest -k expression selecting the term's tests in TESTS
    test_file: str = TESTS  # the test file, when not TESTS (the stepping layer's: tests/test_stepping.py)


def _kernel(term: str, tests: str, path: str, old: str, new: str, test_file: str = TESTS) -> Mutant:
    """The term's mutant in its kernel (``path`` in repro/control), judged by its tests (in ``test_file``) on both loops."""
    return Mutant(term, "both", f"repro/control/{path}", old, new, tests, test_file)


def _stepping(term: str, tests: str, old: str, new: str, path: str = "repro/control/stepping.py") -> Mutant:
    """A stepping-layer term's mutant (Python code both loops run), judged by its tests in tests/test_stepping.py."""
    return Mutant(term, "python", path, old, new, tests, "tests/test_stepping.py")


MUTANTS: list[Mutant] = [
    _kernel("eqs. 10-11 (ZMP weighting)", "eq10_11", "distribution.py", "zx, zy = zmp[0], zmp[1]",
            "zx, zy = -zmp[0], -zmp[1]"),
    _kernel("eq. 12 (joint damping)", "eq12", "torque.py", "tau[i] = tau[i] - damping[i] * dq[i]",
            "tau[i] = tau[i] + damping[i] * dq[i]"),
    _kernel("eq. 13 (gravity compensation)", "eq13", "gaf.py", "f_P[a] = mass * (GRAVITY_Z", "f_P[a] = -mass * (GRAVITY_Z"),
    _kernel("eq. 14 (swing PD)", "eq14", "swing.py", "f_F[j, a] = -kp[a] * (r_F[j, a]", "f_F[j, a] = kp[a] * (r_F[j, a]"),
    _kernel("eq. 15 (GAF compensation)", "eq15", "swing.py", "f_P[a] = f_P[a] - s", "f_P[a] = f_P[a] + s"),
    _kernel("eq. 15 for the swing's moment (departure)", "swing_moment", "swing.py", "return -my / n, mx / n",
            "return my / n, -mx / n"),
    _kernel("ankle damper fed forward (departure)", "ankle_damping", "torque.py", "s = -b / det", "s = b / det"),
    _kernel("eq. 19 (heading PD)", "eq19", "yaw.py", "return -kp * wrap_angle(yaw - yaw_des)",
            "return kp * wrap_angle(yaw - yaw_des)"),
    _kernel("eq. 20 (swing yaw compensation)", "eq20", "yaw.py", "s += (r_F[j, 0] - zmp[0])", "s -= (r_F[j, 0] - zmp[0])"),
    _kernel("eq. 21 (yaw couple B^# tau_z)", "eq21", "yaw.py", "add_yaw_forces(-tau_z, points", "add_yaw_forces(tau_z, points"),
    # eq. 22 is the scenario's (repro/control/swc.py's kernels, called by repro/scenarios/walking.py's references in
    # both loops; numba recompiles a changed file's own kernels, and no other module's kernel calls them)
    Mutant("eq. 22 (mirror, horizontal)", "python", "repro/control/swc.py",
           "return 2.0 * cx - px, 2.0 * cy - py,", "return px, py,", "eq22_swing_sole_lands"),
    Mutant("eq. 22 (clearance, height)", "python", "repro/control/swc.py",
           "return height * py_max(0.0, 1.0 - d_xy / stride)", "return -height * py_max(0.0, 1.0 - d_xy / stride)",
           "eq22_swing_sole_clears"),
    # hopping's energy rule and flight hold live in Python only (repro/scenarios/hopping.py and
    # repro/control/posture.py serve both loops through References)
    Mutant("hopping energy rule (eq. 23's reference velocity)", "python", "repro/scenarios/hopping.py",
           "(1.0 - s) * vz", "(1.0 + s) * vz", "hop_energy_rule"),
    Mutant("hopping flight hold (eq. 12's tau_a)", "python", "repro/control/posture.py",
           "tau = -np.asarray(kp, dtype=float) * (", "tau = np.asarray(kp, dtype=float) * (", "hop_flight_hold"),
    _kernel("eq. 23 (CoM PD, position)", "eq23_position", "gaf.py", "f_u[a] = -kp[a] * e -", "f_u[a] = kp[a] * e -"),
    _kernel("eq. 23 (CoM PD, velocity)", "eq23_velocity", "gaf.py", "* e - kd[a] * de", "* e + kd[a] * de"),
    _kernel("eq. 24 (torso attitude)", "eq24", "attitude.py", "tau[t] += J_hat[0, t] * M[0]", "tau[t] -= J_hat[0, t] * M[0]"),
    _kernel("pelvis hold (departure)", "pelvis", "attitude.py", "tau[i] = tau[i] - w * (J[0, i] * M[0]",
            "tau[i] = tau[i] + w * (J[0, i] * M[0]"),
    _kernel("pelvis hold within the sole's room (departure)", "pelvis_hold_within_the_sole", "attitude.py",
            "dx, dy = -M1 / load, M0 / load", "dx, dy = M1 / load, -M0 / load", ATTITUDE_TESTS),
    _kernel("pelvis hold's excess through the torso (departure)", "pelvis_hold_excess_through_the_torso", "controller.py",
            "torso_attitude_torques(tau, J_hat, torso, (-e0, -e1, 0.0))",
            "torso_attitude_torques(tau, J_hat, torso, (e0, e1, 0.0))", ATTITUDE_TESTS),
    _kernel("eq. 24's yaw held to the pelvis's (departure)", "torso_yaw_held_to_the_pelvis", "controller.py",
            "rpy[2] + math.atan2(R_pel[1, 0], R_pel[0, 0])", "rpy[2] - math.atan2(R_pel[1, 0], R_pel[0, 0])",
            ATTITUDE_TESTS),
    _kernel("eq. 24's yaw rate held to the pelvis's (departure)", "torso_reference_turns_with", "controller.py",
            "(rate[0], rate[1], rate[2] + w_pel[2])", "(rate[0], rate[1], rate[2] - w_pel[2])", ATTITUDE_TESTS),
    _kernel("every stance ankle within its sole's room (departure)", "ankle_bound_on_the_robot", "attitude.py",
            "tau[i] = tau[i] + J[0, i] * x0 + J[1, i] * x1", "tau[i] = tau[i] - J[0, i] * x0 - J[1, i] * x1",
            ATTITUDE_TESTS),
    _kernel("the ankle bound's passive damper (departure)", "ankle_bound_on_the_robot_with_the_dampers", "attitude.py",
            "b0, b1, b2 = damper * h0 / det, damper * h1 / det, damper * h2 / det",
            "b0, b1, b2 = -damper * h0 / det, -damper * h1 / det, -damper * h2 / det", ATTITUDE_TESTS),
    _kernel("every stance ankle's yaw within its sole's friction (departure)", "yaw_bound_on_the_robot", "attitude.py",
            "tau[i] = tau[i] + J[2, i] * x2", "tau[i] = tau[i] - J[2, i] * x2", ATTITUDE_TESTS),
    _kernel("the swing sole's yaw held to the pelvis's heading (departure)", "sole_heading_on_the_robot", "controller.py",
            "yaw = math.atan2(R_pel[1, 0], R_pel[0, 0]) if fl[b].heading else 0.0",
            "yaw = -math.atan2(R_pel[1, 0], R_pel[0, 0]) if fl[b].heading else 0.0", ATTITUDE_TESTS),
    Mutant("the swing sole's corners turned with the pelvis's heading (departure)", "python", "repro/scenarios/walking.py",
           "psi = math.atan2(R[1, 0], R[0, 0])", "psi = -math.atan2(R[1, 0], R[0, 0])", "sole_heading_on_the_robot",
           ATTITUDE_TESTS),
    # the stepping layer (issue 20, a departure) serves both loops (its single-support tick compiled, the rest in Python)
    _stepping("stepping: lateral DCM deviation kept (departure)", "stepping_lateral", "+ (1 - cfg.lateral_gain) * dev",
              "- (1 - cfg.lateral_gain) * dev"),
    _stepping("stepping: learnt bias, update (departure)", "stepping_bias", "np.clip(pl.bias + cfg.bias_gain * err",
              "np.clip(pl.bias - cfg.bias_gain * err"),
    _stepping("stepping: learnt bias, use (departure)", "stepping_bias", "want = want - self.plan.bias",
              "want = want + self.plan.bias"),
    # balance: dcm (issue 20, a departure): the DCM tracking law, its placement, its bias, the swing force bound
    _stepping("stepping: DCM tracking law (departure)", "dcm_law", "(1.0 + self.cfg.dcm_gain / self.omega)",
              "(1.0 - self.cfg.dcm_gain / self.omega)"),
    _stepping("stepping: DCM balance GAF (departure)", "dcm_balance_on_the_robot",
              "w2 * (r_C[0] - zmp[0]), w2 * (r_C[1] - zmp[1])",
              "w2 * (zmp[0] - r_C[0]), w2 * (zmp[1] - r_C[1])", path="repro/scenarios/walking.py"),
    _stepping("stepping: DCM speed reference (departure)", "dcm_speed",
              "b00 = b00 + cfg.speed_gain * (steady_start_xy(",
              "b00 = b00 - cfg.speed_gain * (steady_start_xy("),
    _stepping("stepping: the fast gait above its speed (departure)", "fast_gait", "not speed > self.fast_above",
              "not speed < self.fast_above", path="repro/schema.py"),
    _stepping("stepping: speed rate bound (departure)", "speed_rate", "pl.v_step + dv)",
              "pl.v_step - dv)"),
    _stepping("stepping: the step's mean speed (departure)", "speed_rate", "(com_x - pl.td_state[1])",
              "(pl.td_state[1] - com_x)"),
    _stepping("stepping: the kept speed's bound (departure)", "kept_speed",
              "v = min(max(v, -cfg.max_kept_speed), cfg.max_kept_speed)",
              "v = max(min(v, -cfg.max_kept_speed), cfg.max_kept_speed)"),
    _stepping("stepping: speed loop (departure)", "speed_loop", "min(max(pl.v_target - pl.v_step,",
              "min(max(pl.v_step - pl.v_target,"),
    _stepping("stepping: the frozen landing re-planned after a push (departure)", "unfreeze",
              "return math.sqrt(d0 * d0 + d1 * d1) > distance", "return math.sqrt(d0 * d0 + d1 * d1) < distance"),
    _stepping("stepping: speed memory (departure)", "speed_memory", "pl.v_given += cfg.speed_memory * (pl.v_step - pl.v_given)",
              "pl.v_given += cfg.speed_memory * (pl.v_given - pl.v_step)"),
    _stepping("stepping: the trunk's CoM, the legs' part left out (departure)", "trunk_com",
              "c[:2] - legs[:2], v[:2] - legs[2:]",
              "c[:2] + legs[:2], v[:2] + legs[2:]"),
    _stepping("stepping: DCM lateral deviation kept (departure)", "dcm_placement",
              "+ (1.0 - g) * (dev / E)",
              "- (1.0 - g) * (dev / E)"),
    _stepping("stepping: a deviation towards the swing side removed whole (departure)", "outward_deadbeat",
              "cfg.outward_deadbeat and s * dev < 0.0", "cfg.outward_deadbeat and s * dev > 0.0"),
    _stepping("stepping: DCM start-offset bias, update (departure)", "dcm_bias",
              "np.clip(cfg.bias_gain * err + pl.bias",
              "np.clip(-cfg.bias_gain * err + pl.bias"),
    _stepping("stepping: DCM start-offset bias, use (departure)", "dcm_bias",
              "(xiT[0] - b0[0] + bias[0], xiT[1] - b0[1] + bias[1])",
              "(xiT[0] - b0[0] - bias[0], xiT[1] - b0[1] - bias[1])"),
    _stepping("stepping: swing PD bound (departure)", "pd_bound", "k = max_force / n",
              "k = n / max_force"),
    _stepping("stepping: the quick inner step (departure)", "inner_margin",
              "return margin >= 0.0 and side * dy < w_lo - margin", "return margin >= 0.0 and side * dy > w_lo - margin"),
    _stepping("stepping: the lagging swing sole held up (departure)", "landing_hold",
              "and math.sqrt(e0 * e0 + e1 * e1) > hold", "and math.sqrt(e0 * e0 + e1 * e1) < hold"),
    _stepping("stepping: the torso counter-rotation's bound (departure)", "torso_counter_limit",
              "m0, m1 = min(max(k * m[0], -lim), lim), min(max(k * m[1], -lim), lim)",
              "m0, m1 = max(min(k * m[0], -lim), lim), max(min(k * m[1], -lim), lim)",
              path="repro/scenarios/walking.py"),
    _stepping("stepping: torso counter-rotation (departure)", "torso_counter",
              "rpy = np.array([-m0 / kp, -m1 / kp, 0.0])",
              "rpy = np.array([m0 / kp, m1 / kp, 0.0])", path="repro/scenarios/walking.py"),
]

# the unmutated tests each slot runs first (they must pass; the compiled ones warm the slot's numba cache)
BASELINES = ("compiled or eq22", "python or eq21 or eq10_11_ground")


@dataclass
class Outcome:
    mutant: Mutant
    caught_by: str | None  # the first failing test, or None
    seconds: float
    note: str = ""


def patch(text: str, m: Mutant) -> str:
    """``text`` with the mutant's one occurrence of ``old`` replaced; ValueError unless it occurs exactly once."""
    n = text.count(m.old)
    if n != 1:
        raise ValueError(f"{m.path}: the text {m.old!r} of the {m.term} mutant occurs {n} times (expected once): "
                         "update repro/mutations.py's MUTANTS after a refactor")
    return text.replace(m.old, m.new)


def make_slot(base: Path, k: int) -> Path:
    slot = base / f"slot{k}"
    for name in COPIED:
        src = ROOT / name
        if src.is_dir():
            shutil.copytree(src, slot / name, ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
        else:
            slot.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, slot / name)
    return slot


def pytest_run(slot: Path, expr: str, test_file: str = TESTS) -> tuple[int, str]:
    """Run the tests of ``test_file`` selected by ``expr`` in ``slot``; (return code, output)."""
    env = dict(os.environ, PYTHONPATH=str(slot), NUMBA_CACHE_DIR=str(slot / ".numba"), REPRO_NUMBA_CACHE_KEYED="0",
               MPLBACKEND="Agg")
    cmd = [sys.executable, "-m", "pytest", "-x", "-q", "-rf", "-p", "no:cacheprovider", test_file, "-k", expr]
    res = subprocess.run(cmd, cwd=slot, env=env, capture_output=True, text=True)
    return res.returncode, res.stdout + res.stderr


def drop_stale_cache(slot: Path) -> None:
    for f in (slot / ".numba").rglob("*"):
        if f.is_file() and STALE.match(f.name):
            f.unlink()


def run_mutant(slot: Path, m: Mutant) -> Outcome:
    t0 = time.perf_counter()
    target = slot / m.path
    clean = (ROOT / m.path).read_text()
    target.write_text(patch(clean, m))
    try:
        if m.path in KERNELS:
            drop_stale_cache(slot)
        rc, out = pytest_run(slot, m.tests, m.test_file)
    finally:
        target.write_text(clean)
    failed = re.findall(r"^FAILED \S+::(\S+)", out, flags=re.M)
    if rc == 1 and failed:
        return Outcome(m, failed[0], time.perf_counter() - t0)
    note = ""
    if rc != 0:  # not a test failure: an error (collection, import) or no test selected (5)
        last = out.strip().splitlines()[-1] if out.strip() else ""
        note = f"(pytest exit {rc}: {last})"
    return Outcome(m, None, time.perf_counter() - t0, note)


def run_all(mutants: list[Mutant] = MUTANTS, slots: int = 2) -> list[Outcome]:
    for m in mutants:  # every pattern checked before anything runs
        patch((ROOT / m.path).read_text(), m)
    with tempfile.TemporaryDirectory(prefix="repro-mutations-") as tmp:
        paths = [make_slot(Path(tmp), k) for k in range(slots)]
        # the unmutated tests, split over the two slots (or all in one)
        baselines = BASELINES if slots == len(BASELINES) else (" or ".join(f"({e})" for e in BASELINES),)
        with ThreadPoolExecutor(slots) as pool:
            base = list(pool.map(lambda a: pytest_run(*a), zip(paths, baselines)))
        for expr, (rc, out) in zip(baselines, base):
            if rc != 0:
                tail = "\n".join(out.strip().splitlines()[-15:])
                raise SystemExit(f"the unmutated tests fail (-k {expr!r}), so no mutant can be judged:\n{tail}")
        free: Queue = Queue()
        for p in paths:
            free.put(p)

        def job(m: Mutant) -> Outcome:
            slot = free.get()
            try:
                out = run_mutant(slot, m)
            finally:
                free.put(slot)
            print(f"  {'caught' if out.caught_by else 'NOT CAUGHT'}: {m.term}, {m.loop} ({out.seconds:.0f} s)", flush=True)
            return out

        order = sorted(mutants, key=lambda m: m.path not in KERNELS)  # the recompiling ones first
        with ThreadPoolExecutor(slots) as pool:
            done = list(pool.map(job, order))
    return sorted(done, key=lambda o: mutants.index(o.mutant))


def table(outcomes: list[Outcome]) -> str:
    rows = [("term", "loop", "patched file", "catching test", "time")]
    rows += [(o.mutant.term, o.mutant.loop, o.mutant.path, o.caught_by or f"NOT CAUGHT {o.note}".strip(),
              f"{o.seconds:.0f} s") for o in outcomes]
    w = [max(len(r[i]) for r in rows) for i in range(4)]
    lines = [" | ".join(c.ljust(w[i]) if i < 4 else c for i, c in enumerate(r)) for r in rows]
    lines.insert(1, "-+-".join("-" * x for x in w) + "-+------")
    return "\n".join(lines)


def parse_args(argv: list[str] | None = None):
    """``--only TEXT`` (repeatable): the mutants whose term contains TEXT; ``--slots N``; ``--list``; ``--help``."""
    import argparse
    parser = argparse.ArgumentParser(prog="python -m repro.mutations", description="Negate each control term's sign "
                                     "in turn (MUTANTS) and check that one of its physical tests fails; exit 0 when all are caught.")
    parser.add_argument("--only", action="append", default=[], metavar="TEXT",
                        help="run only the mutants whose term contains TEXT (repeatable; case-insensitive)")
    parser.add_argument("--slots", type=int, default=2, choices=(1, 2), help="repository copies run side by side (default 2)")
    parser.add_argument("--list", action="store_true", help="list the mutants and exit")
    args = parser.parse_args(argv)
    chosen = [m for m in MUTANTS if not args.only or any(t.lower() in m.term.lower() for t in args.only)]
    if not chosen:
        parser.error(f"--only {args.only}: no mutant's term contains it (see --list)")
    return args, chosen


def main(argv: list[str] | None = None) -> int:
    args, chosen = parse_args(argv)
    if args.list:
        print("\n".join(f"{m.term} | {m.loop} | {m.path}" for m in chosen))
        return 0
    t0 = time.perf_counter()
    print(f"sign mutations: {len(chosen)} mutants of {len({m.term for m in chosen})} terms, tests {TESTS}, {args.slots} slots")
    outcomes = run_all(chosen, slots=args.slots)
    caught = sum(o.caught_by is not None for o in outcomes)
    print(table(outcomes))
    print(f"total {time.perf_counter() - t0:.0f} s")
    print(f"sign mutations caught: {caught}/{len(outcomes)}")
    return 0 if caught == len(outcomes) else 1


if __name__ == "__main__":
    sys.exit(main())

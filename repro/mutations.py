"""Sign mutations: negate each control term in turn, in every loop that computes it, and run its physical tests.

``make mutations`` (``python -m repro.mutations``). For each entry of ``MUTANTS`` (a term, the
loop whose code it patches, the file, an exact text and its negation), in a temporary copy of
the repository (``repro/``, ``tests/``, ``configs/``, ``pyproject.toml``; the working tree is
never edited) the text is replaced, asserting that it occurs exactly once so that a refactor
fails here loudly instead of testing an unmutated program; then pytest runs that term's tests
of ``tests/test_terms.py`` on that loop (``-k``, ``-x``) with ``PYTHONPATH`` and
``NUMBA_CACHE_DIR`` pointing into the copy. A mutant is caught when a test fails. Two copies
("slots") run side by side; each first runs the unmutated tests (they must pass, and they warm
the slot's numba cache). For a mutant of ``repro/fast/controller.py`` the cache entries of that
file and of the loop functions that call it are deleted, since numba's cache does not see
changes in a callee's file. Prints a table and, last, ``sign mutations caught: K/N``; exits 0
only when K = N.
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
FAST = "repro/fast/controller.py"
# numba cache entries to drop for a mutant of FAST: its own, and those of repro/fast/loop.py's functions that call it
STALE = re.compile(r"^(controller\.|loop\.(_forces|_torques|step|step_forces|step_torques)-)")


@dataclass(frozen=True)
class Mutant:
    term: str  # the paper's equation (or departure)
    loop: str  # python | compiled: whose code is patched
    path: str  # file in the repository
    old: str  # exact text, occurring once
    new: str  # the same with the term's sign negated
    tests: str  # pytest -k expression selecting the term's tests in TESTS
    test_file: str = TESTS  # the test file, when not TESTS (the stepping layer's: tests/test_stepping.py)


def _both(term: str, tests: str, python: tuple[str, str, str], compiled: tuple[str, str]) -> list[Mutant]:
    """The term's mutant in its Python module (path, old, new) and in FAST (old, new), with the tests of each loop."""
    return [Mutant(term, "python", *python, f"{tests} and python"),
            Mutant(term, "compiled", FAST, *compiled, f"{tests} and compiled")]


MUTANTS: list[Mutant] = [
    *_both("eqs. 10-11 (ZMP weighting)", "eq10_11",
           ("repro/control/distribution.py", "np.array([zmp[0], zmp[1], 1.0])", "np.array([-zmp[0], -zmp[1], 1.0])"),
           ("zx, zy = zmp_des[0], zmp_des[1]", "zx, zy = -zmp_des[0], -zmp_des[1]")),
    *_both("eq. 12 (joint damping)", "eq12",
           ("repro/control/torque.py", "reshape(-1) - damping * dq", "reshape(-1) + damping * dq"),
           ("tau[i] = tau[i] - damping[i] * dq[i]", "tau[i] = tau[i] + damping[i] * dq[i]")),
    *_both("eq. 13 (gravity compensation)", "eq13",
           ("repro/control/gaf.py", "f_P = mass * GRAVITY - np.asarray", "f_P = -mass * GRAVITY - np.asarray"),
           ("f_P[a] = mass * (GRAVITY_Z", "f_P[a] = -mass * (GRAVITY_Z")),
    *_both("eq. 14 (swing PD)", "eq14",
           ("repro/control/swing.py", "return -kp * (np.asarray(r_F) - r_des)", "return kp * (np.asarray(r_F) - r_des)"),
           ("f_F[j, a] = -par[P_SW_KP + a]", "f_F[j, a] = par[P_SW_KP + a]")),
    *_both("eq. 15 (GAF compensation)", "eq15",
           ("repro/control/swing.py", "return np.asarray(f_P) - np.asarray(f_F)", "return np.asarray(f_P) + np.asarray(f_F)"),
           ("f_P[a] = f_P[a] - s", "f_P[a] = f_P[a] + s")),
    *_both("eq. 19 (heading PD)", "eq19",
           ("repro/control/yaw.py", "return -kp * wrap_angle(yaw - yaw_des)", "return kp * wrap_angle(yaw - yaw_des)"),
           ("tau_z += -par[P_YAW_KP]", "tau_z += par[P_YAW_KP]")),
    *_both("eq. 20 (swing yaw compensation)", "eq20",
           ("repro/control/yaw.py", "return float(np.sum(d[:, 0] * f[:, 1]", "return -float(np.sum(d[:, 0] * f[:, 1]"),
           ("        tau_z += s\n", "        tau_z -= s\n")),
    *_both("eq. 21 (yaw couple B^# tau_z)", "eq21",
           ("repro/control/yaw.py", "distribute_yaw_moment(-tau_z,", "distribute_yaw_moment(tau_z,"),
           ("s = -tau_z / bb", "s = tau_z / bb")),
    # eq. 22 lives in Python only (repro/scenarios/walking.py and repro/control/swc.py serve both loops)
    Mutant("eq. 22 (mirror, horizontal)", "python", "repro/control/swc.py",
           "target = (2 * cx - px, 2 * cy - py,", "target = (px, py,", "eq22_swing_sole_lands"),
    Mutant("eq. 22 (clearance, height)", "python", "repro/control/swc.py",
           "return height * max(0.0, 1.0 - d_xy / stride)", "return -height * max(0.0, 1.0 - d_xy / stride)",
           "eq22_swing_sole_clears"),
    # hopping's energy rule and flight hold live in Python only (repro/scenarios/hopping.py and
    # repro/control/posture.py serve both loops through References)
    Mutant("hopping energy rule (eq. 23's reference velocity)", "python", "repro/scenarios/hopping.py",
           "(1.0 - s) * vz", "(1.0 + s) * vz", "hop_energy_rule"),
    Mutant("hopping flight hold (eq. 12's tau_a)", "python", "repro/control/posture.py",
           "tau[held] = -kp[held] * (", "tau[held] = kp[held] * (", "hop_flight_hold"),
    *_both("eq. 23 (CoM PD, position)", "eq23_position",
           ("repro/control/gaf.py", "return -np.asarray(kp) * e -", "return np.asarray(kp) * e -"),
           ("f_u = -par[P_KP + a] * e -", "f_u = par[P_KP + a] * e -")),
    *_both("eq. 23 (CoM PD, velocity)", "eq23_velocity",
           ("repro/control/gaf.py", "* e - np.asarray(kd) * de", "* e + np.asarray(kd) * de"),
           ("* e - par[P_KD + a] * de", "* e + par[P_KD + a] * de")),
    *_both("eq. 24 (torso attitude)", "eq24",
           ("repro/control/attitude.py", "return J_w_torso.T @ M", "return -(J_w_torso.T @ M)"),
           ("tau[t] += J_hat[0, t] * M[0]", "tau[t] -= J_hat[0, t] * M[0]")),
    *_both("pelvis hold (departure)", "pelvis",
           ("repro/control/attitude.py", "tau = tau - w * (J.T @ M)", "tau = tau + w * (J.T @ M)"),
           ("tau[i] = tau[i] - w * (J[0, i] * M[0]", "tau[i] = tau[i] + w * (J[0, i] * M[0]")),
    # the stepping layer (issue 20, a departure) lives in Python only and serves both loops
    Mutant("stepping: lateral DCM deviation kept (departure)", "python", "repro/control/stepping.py",
           "+ (1 - cfg.lateral_gain) * dev", "- (1 - cfg.lateral_gain) * dev", "stepping_lateral", "tests/test_stepping.py"),
    Mutant("stepping: learnt bias, update (departure)", "python", "repro/control/stepping.py",
           "np.clip(pl.bias + cfg.bias_gain * err", "np.clip(pl.bias - cfg.bias_gain * err", "stepping_bias",
           "tests/test_stepping.py"),
    Mutant("stepping: learnt bias, use (departure)", "python", "repro/control/stepping.py",
           "want = want - self.plan.bias", "want = want + self.plan.bias", "stepping_bias", "tests/test_stepping.py"),
]

# the unmutated tests each slot runs first (they must pass; the compiled ones warm the slot's numba cache)
BASELINES = ("compiled or eq22", "python or (compiled and (eq21 or eq10_11_measured))")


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
        if m.path == FAST:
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
        with ThreadPoolExecutor(slots) as pool:
            base = list(pool.map(lambda a: pytest_run(*a), zip(paths, BASELINES[:slots])))
        for expr, (rc, out) in zip(BASELINES, base):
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

        order = sorted(mutants, key=lambda m: m.loop != "compiled")  # the recompiling ones first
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


def main() -> int:
    t0 = time.perf_counter()
    print(f"sign mutations: {len(MUTANTS)} mutants of {len({m.term for m in MUTANTS})} terms, tests {TESTS}, 2 slots")
    outcomes = run_all()
    caught = sum(o.caught_by is not None for o in outcomes)
    print(table(outcomes))
    print(f"total {time.perf_counter() - t0:.0f} s")
    print(f"sign mutations caught: {caught}/{len(outcomes)}")
    return 0 if caught == len(outcomes) else 1


if __name__ == "__main__":
    sys.exit(main())

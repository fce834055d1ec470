"""A cold compile shared between reproduce-all's workers: each compiles its part of the kernels once.

numba compiles a kernel when it is first called, with every kernel it calls, and a compile holds one
core. With an empty cache each of reproduce-all's two workers used to compile the whole tree of the
compiled step itself, the same 17-21 s of CPU twice over, before its first run could start
(docs/performance.md, "Compile time"). The plan (``repro/fast/compile_plan.json``) lists the
kernels the shipped configs compile, with the argument types each is compiled for, in two phases:

1. the subtrees under the roots (``_sense``, ``_forces``, ``_torques``, ``_finish``, the QP's
   ``project`` ...), each compiled with its callees;
2. the roots the loop calls from Python (``step``, ``step_forces``, ``step_torques`` ...), which
   then find every callee in the cache.

Worker i of n compiles its share of each phase (the longest first, each to the least loaded
worker), marks each entry done in the cache folder (``PLAN_DIR``) and waits for the other workers'
marks before the next phase, so no kernel is compiled twice; then it runs its jobs. With a warm
cache every entry loads from it instead (the run would load it anyway). The plan only orders
compiles: a stale entry (a kernel renamed, other argument types) is skipped, and a worker that
waits longer than ``WAIT_S`` compiles what it needs itself. ``python -m repro.precompile`` records
the plan anew from a cold compile of every shipped config (``record_configs``);
tests/test_jit_cache.py checks that the committed plan names the kernels and types the runs use.
"""
from __future__ import annotations

import base64
import importlib
import json
import os
import pickle
import shutil
import sys
import tempfile
import time
from pathlib import Path

PLAN = Path(__file__).resolve().parent / "fast" / "compile_plan.json"
PLAN_DIR = "compile-plan"  # the marks, in the keyed cache folder (repro.jit.cache_dir)
WAIT_S = 120.0  # s a worker waits for another's marks before it goes on
START_WAIT_S = 10.0  # s after which a worker that has not started is not waited for
CONFIGS = Path(__file__).resolve().parent.parent / "configs"


def record_configs() -> list[str]:
    """Every shipped figure config (configs/*.yaml): together they take every path of the compiled loop."""
    return sorted(p.stem for p in CONFIGS.glob("*.yaml"))


def _kernel(name: str):
    module, qualname = name.split(":")
    obj = importlib.import_module(module)
    for part in qualname.split("."):
        obj = getattr(obj, part)
    return obj


def record(configs=None, duration: float = 0.01) -> dict:
    """The plan, from numba's compile events of short runs of ``configs`` (default ``record_configs()``; call with an
    empty cache)."""
    # not a ``from numba`` line: repro.jit keys the compiled-code cache on every file that has one, and this file
    # holds no kernel
    event = importlib.import_module("numba.core.event")

    from repro.config import load_config
    from repro.run import run_config

    stack, done = [], []

    class Listener(event.Listener):
        def on_start(self, e):
            stack.append((e.data["dispatcher"], e.data["args"], time.perf_counter(), []))

        def on_end(self, e):
            disp, args, t0, children = stack.pop()
            entry = {"kernel": f"{disp.py_func.__module__}:{disp.py_func.__qualname__}", "args": args,
                     "seconds": time.perf_counter() - t0, "children": children}
            (stack[-1][3] if stack else done).append(entry)

    listener = Listener()
    event.register("numba:compile", listener)
    configs = record_configs() if configs is None else configs
    try:
        for name in configs:
            with tempfile.TemporaryDirectory() as out:
                run_config(load_config(CONFIGS / f"{name}.yaml", [f"duration={duration}"]), Path(out))
    finally:
        event.unregister("numba:compile", listener)

    def ours(e):
        return e["kernel"].startswith("repro.")

    def encode(e, seconds):
        return {"kernel": e["kernel"], "seconds": round(seconds, 3),
                "args": base64.b64encode(pickle.dumps(e["args"])).decode()}

    subtrees = [encode(c, c["seconds"]) for root in done for c in root["children"] if ours(c)]
    roots = [encode(r, r["seconds"] - sum(c["seconds"] for c in r["children"])) for r in done if ours(r)]
    return {"phases": [subtrees, roots], "recorded_from": list(configs)}


def load_plan(path: Path = PLAN) -> list[list[dict]]:
    """The plan's phases; empty when the file is missing or unreadable."""
    try:
        return json.loads(Path(path).read_text())["phases"]
    except (OSError, ValueError, KeyError):
        return []


def share(entries: list[dict], n: int) -> list[list[int]]:
    """Entry indices per worker: the longest first, each to the least loaded worker (LPT)."""
    load, parts = [0.0] * n, [[] for _ in range(n)]
    for i in sorted(range(len(entries)), key=lambda i: -entries[i]["seconds"]):
        w = load.index(min(load))
        parts[w].append(i)
        load[w] += entries[i]["seconds"]
    return parts


def _mark(marks: Path, phase: int, i: int, ok: bool) -> None:
    marks.mkdir(parents=True, exist_ok=True)
    tmp = marks / f".{phase}-{i}.{os.getpid()}"
    tmp.write_text("ok" if ok else "skipped")
    os.replace(tmp, marks / f"{phase}-{i}")


def compile_entry(entry: dict) -> bool:
    """Compile (or load from the cache) one plan entry; False when it is stale."""
    try:
        disp = _kernel(entry["kernel"])
        disp.compile(pickle.loads(base64.b64decode(entry["args"])))
        return True
    except Exception:  # a renamed kernel, argument types it no longer takes: the run compiles what it needs
        return False


def run(index: int, workers: int, plan: list[list[dict]] | None = None, marks: Path | None = None,
        wait_s: float = WAIT_S, session: str | None = None) -> dict:
    """Worker ``index`` of ``workers``: its share of each phase, then wait for the others' (module docstring).

    ``session`` names this pool: each worker says it started (``marks/sessions/SESSION/INDEX``), and entries
    of a worker that has not started within ``START_WAIT_S`` are not waited for. Returns what it did: the
    entries compiled or loaded, the stale ones, and the seconds waited."""
    from repro import jit

    plan = load_plan() if plan is None else plan
    if marks is None:
        marks = Path(jit.cache_dir()) / PLAN_DIR
    started = marks / "sessions" / session if session else None
    if started is not None:
        started.mkdir(parents=True, exist_ok=True)
        (started / str(index)).touch()
    t_start = time.perf_counter()
    did = {"compiled": 0, "stale": 0, "waited_s": 0.0}
    for phase, entries in enumerate(plan):
        parts = share(entries, workers)
        for i in parts[index]:
            ok = compile_entry(entries[i])
            did["compiled" if ok else "stale"] += 1
            _mark(marks, phase, i, ok)
        owner = {i: w for w, part in enumerate(parts) for i in part}
        t0 = time.perf_counter()
        pending = list(range(len(entries)))
        while True:
            pending = [i for i in pending if not (marks / f"{phase}-{i}").exists()]
            if started is not None and time.perf_counter() - t_start > START_WAIT_S:
                pending = [i for i in pending if (started / str(owner[i])).exists()]
            if not pending or time.perf_counter() - t0 > wait_s:
                break
            time.sleep(0.02)
        did["waited_s"] += time.perf_counter() - t0
    return did


def init_worker(counter, workers: int, session: str) -> None:
    """``ProcessPoolExecutor`` initializer: take the next worker index from ``counter`` and ``run`` its share."""
    with counter.get_lock():
        index = counter.value
        counter.value += 1
    from repro import jit

    if workers > 1 and jit.keyed() and index < workers:
        try:
            run(index, workers, session=session)
        except OSError:  # marks that cannot be written (a read-only cache): the runs compile what they need
            pass


def end_session(session: str) -> None:
    """Remove a pool's start marks (the entries' marks stay: they say what the cache holds)."""
    from repro import jit

    shutil.rmtree(Path(jit.cache_dir()) / PLAN_DIR / "sessions" / session, ignore_errors=True)


def _signature(plan_phases) -> list[list[tuple[str, str]]]:
    return [sorted((e["kernel"], str(pickle.loads(base64.b64decode(e["args"])))) for e in p) for p in plan_phases]


def main(argv: list[str]) -> int:
    """``python -m repro.precompile [--check]``: record the plan from a cold compile in a temporary cache and write
    PLAN; with ``--check``, exit 1 when it differs from the committed one (its kernels and types; not the seconds)."""
    if os.environ.get("REPRO_PLAN_RECORDING") != "1":  # numba reads the cache folder on import: a fresh process
        import subprocess

        with tempfile.TemporaryDirectory() as cache:
            env = dict(os.environ, NUMBA_CACHE_DIR=cache, REPRO_PLAN_RECORDING="1")
            return subprocess.call([sys.executable, "-m", "repro.precompile", *argv], env=env)
    plan = record()
    if "--check" in argv:
        if _signature(plan["phases"]) != _signature(load_plan()):
            print(f"{PLAN} is not what a cold compile of configs/*.yaml records: "
                  "write it again with python -m repro.precompile", file=sys.stderr)
            return 1
        print(f"{PLAN}: current")
        return 0
    PLAN.write_text(json.dumps(plan, indent=1) + "\n")
    n = [len(p) for p in plan["phases"]]
    total = sum(e["seconds"] for p in plan["phases"] for e in p)
    print(f"wrote {PLAN}: {n[0]} subtrees and {n[1]} roots, {total:.1f} s of compile")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

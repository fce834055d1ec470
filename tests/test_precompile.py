"""reproduce-all's shared cold compile (repro.precompile): the plan is current, shared out, and each worker's part
is compiled once, the others waiting for it."""
from __future__ import annotations

import base64
import json
import os
import pickle
import subprocess
import sys

from numba.core import types

from repro import precompile


def test_the_committed_plan_is_what_a_cold_compile_records():
    """A cold compile (an empty cache of its own) of the shipped paths records the committed plan's kernels and types."""
    out = subprocess.run([sys.executable, "-m", "repro.precompile", "--check"], capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stderr
    kernels = {e["kernel"] for p in precompile.load_plan() for e in p}
    assert {"repro.fast.loop:step", "repro.fast.loop:step_forces", "repro.fast.loop:step_torques",
            "repro.control.qp:project"} <= kernels


def test_the_longest_entries_are_shared_out_first_to_the_least_loaded_worker():
    entries = [{"seconds": s} for s in (1.0, 4.0, 3.0, 2.0, 2.0)]
    parts = precompile.share(entries, 2)
    assert sorted(i for p in parts for i in p) == list(range(5))  # each entry once
    assert parts == [[1, 4], [2, 3, 0]]  # 4 + 2 against 3 + 2 + 1
    assert precompile.share(entries, 1) == [[1, 2, 3, 4, 0]]


def _plan(*kernels):
    return [{"kernel": k, "seconds": 1.0, "args": base64.b64encode(pickle.dumps(a)).decode()} for k, a in kernels]


def test_a_stale_entry_is_skipped_and_marked_so_no_worker_waits_for_it(tmp_path):
    f3 = types.Array(types.float64, 1, "C")
    plan = [_plan(("repro.control.rotations:no_such_kernel", (f3, f3)), ("repro.control.rotations:dot3", (f3, f3)))]
    did = precompile.run(0, 1, plan, tmp_path / "marks", wait_s=5.0)
    assert did["stale"] == 1 and did["compiled"] == 1 and did["waited_s"] < 1.0
    assert sorted(p.name for p in (tmp_path / "marks").iterdir()) == ["0-0", "0-1"]
    assert (tmp_path / "marks" / "0-0").read_text() == "skipped"


WORKER = """
import json, sys
from pathlib import Path
from numba.core import event
from repro import precompile
compiled = []
class L(event.Listener):
    def on_start(self, e): compiled.append(e.data["dispatcher"].py_func.__qualname__)
    def on_end(self, e): pass
event.register("numba:compile", L())
plan = json.loads(Path(sys.argv[3]).read_text())
did = precompile.run(int(sys.argv[1]), int(sys.argv[2]), plan, Path(sys.argv[4]), wait_s=60.0)
print(json.dumps({"did": did, "compiled": compiled}))
"""


def test_two_workers_compile_disjoint_shares_and_the_roots_after_both(tmp_path):
    """Phase 0: two leaf kernels, one per worker; phase 1: a kernel calling both (through rotation_vector_error),
    compiled once their marks are in, so that neither leaf is compiled again. An empty cache of its own."""
    f, t3 = types.float64, types.UniTuple(types.float64, 3)
    a1, a2 = types.Array(types.float64, 1, "C"), types.Array(types.float64, 2, "C")
    plan = [_plan(("repro.control.rotations:dot3", (a1, t3)), ("repro.control.rotations:rpy_matrix", (f, f, f))),
            _plan(("repro.control.attitude:attitude_moment", (a2, a1, t3, t3, f, f, t3)))]
    (tmp_path / "plan.json").write_text(json.dumps(plan))
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "cache"))
    procs = [subprocess.Popen([sys.executable, "-c", WORKER, str(i), "2", str(tmp_path / "plan.json"), str(tmp_path / "marks")],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env) for i in range(2)]
    outs = [p.communicate(timeout=300) for p in procs]
    assert all(p.returncode == 0 for p in procs), [e for _, e in outs]
    res = [json.loads(o.strip().splitlines()[-1]) for o, _ in outs]
    assert sum(r["did"]["compiled"] for r in res) == 3 and not any(r["did"]["stale"] for r in res)
    compiled = [name for r in res for name in r["compiled"]]
    for name in ("dot3", "rpy_matrix", "attitude_moment", "rotation_vector_error"):
        assert compiled.count(name) == 1, compiled  # once on the two workers together
    assert {"dot3", "rpy_matrix"} & set(res[0]["compiled"]) and {"dot3", "rpy_matrix"} & set(res[1]["compiled"])


def test_a_worker_that_never_starts_is_not_waited_for(tmp_path, monkeypatch):
    """Worker 0 of 2 in a session where worker 1 never comes: it stops waiting after START_WAIT_S, not WAIT_S."""
    monkeypatch.setattr(precompile, "START_WAIT_S", 0.5)
    f3 = types.Array(types.float64, 1, "C")
    plan = [_plan(("repro.control.rotations:dot3", (f3, f3)), ("repro.control.rotations:dot3", (f3, f3)))]
    did = precompile.run(0, 2, plan, tmp_path / "marks", wait_s=60.0, session="s")
    assert did["compiled"] == 1 and did["waited_s"] < 5.0

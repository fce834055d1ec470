"""How a run ends when it does not end well (issue 22): interrupted, diverged, error; always with its trace so far."""
import json
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from repro.cli import app
from repro.run import non_finite
from repro.traces import read_trace

ROOT = Path(__file__).resolve().parent.parent
STAND = ROOT / "configs" / "stand_push.yaml"
runner = CliRunner()

CONTROLLERS = textwrap.dedent('''
    import numpy as np
    from repro.control.custom import JointPD

    class RaisesAtTick5(JointPD):
        """A controller that works for 5 ticks, then raises."""
        ticks = 0

        def compute(self, refs):
            self.ticks += 1
            if self.ticks > 5:
                raise RuntimeError("boom in compute")
            return super().compute(refs)

    class NaNTorques(JointPD):
        """A controller whose torques turn NaN after 5 ticks."""
        ticks = 0

        def compute(self, refs):
            self.ticks += 1
            cmd = super().compute(refs)
            if self.ticks > 5:
                cmd.tau = np.full_like(cmd.tau, np.nan)
            return cmd
''')


@pytest.fixture
def controllers(tmp_path, monkeypatch):
    (tmp_path / "bad_controllers.py").write_text(CONTROLLERS)
    monkeypatch.syspath_prepend(str(tmp_path))
    return "bad_controllers"


def _run(out, *extra):
    return runner.invoke(app, ["run", str(STAND), "--out", str(out), "--set", "duration=0.05", "--set", "sim.loop=python",
                               *extra])


def test_a_controller_that_raises_ends_in_status_error_with_its_trace_and_one_line(tmp_path, controllers):
    out = tmp_path / "run"
    res = _run(out, "--controller", f"{controllers}:RaisesAtTick5")
    assert res.exit_code == 1, res.output
    assert "Traceback" not in res.output
    last = res.output.strip().splitlines()[-1]
    assert f"{controllers}:RaisesAtTick5" in last and "RuntimeError: boom in compute" in last
    meta = json.loads((out / "meta.json").read_text())
    assert meta["status"] == "error" and meta["error"] == "RuntimeError: boom in compute"
    assert meta["t_end"] == pytest.approx(0.005)  # the 6th tick, 1 ms apart
    trace = read_trace(out / "trace.csv")
    assert len(trace) == 1 and trace.t.iloc[-1] <= meta["t_end"]  # the row logged at t = 0


def test_non_finite_torques_end_in_status_diverged_never_ok(tmp_path, controllers):
    out = tmp_path / "run"
    res = _run(out, "--controller", f"{controllers}:NaNTorques")
    assert res.exit_code == 1, res.output
    meta = json.loads((out / "meta.json").read_text())
    assert meta["status"] == "diverged" and "non-finite joint torques" in meta["fall_reason"]
    assert "status diverged" in res.output.strip().splitlines()[-1]
    assert (out / "trace.csv").is_file()


def test_non_finite_names_what_went_non_finite():
    assert non_finite(0.5, joint_torques=np.zeros(3), contact_forces=np.zeros((8, 3))) is None
    msg = non_finite(0.5, joint_torques=np.zeros(3), contact_forces=np.array([[0.0, np.inf, 0.0]]))
    assert msg == "diverged: non-finite contact forces at t = 0.5000 s"
    assert "state" in non_finite(1.0, state=np.array([np.nan]))


@pytest.mark.parametrize("sig,loop", [(signal.SIGINT, "python"), (signal.SIGTERM, "python"),
                                      pytest.param(signal.SIGTERM, "compiled", marks=pytest.mark.slow)])
def test_a_signal_stops_the_run_at_a_control_tick_writes_the_trace_so_far_and_exits_130(tmp_path, sig, loop):
    out = tmp_path / "run"
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    # no push: the robot stands for the 60 s, so the signal (after 2 s of wall) stops a running run, however fast
    # the loop is (with the config's push it falls at 2.3 s, which a loop at 1.2 x real time reaches first)
    proc = subprocess.Popen([sys.executable, "-m", "repro", "run", str(STAND), "--out", str(out), "--set", "duration=60",
                             "--set", "scenario.push_force=0", "--set", f"sim.loop={loop}"], stderr=subprocess.PIPE,
                            text=True, env=env, cwd=tmp_path)
    assert proc.stderr.readline().startswith("read ")  # the run is about to start
    time.sleep(2.0)
    proc.send_signal(sig)
    err = proc.stderr.read()
    assert proc.wait(timeout=60) == 130, err
    assert "Traceback" not in err, err
    lines = err.strip().splitlines()
    assert "status interrupted" in lines[-1] and all(ln.startswith("stand_push: ") for ln in lines[:-1]), err  # progress
    meta = json.loads((out / "meta.json").read_text())
    assert meta["status"] == "interrupted" and signal.Signals(sig).name in meta["fall_reason"]
    assert 0.0 <= meta["t_end"] < 60.0
    trace = read_trace(out / "trace.csv")
    assert trace.t.iloc[-1] <= meta["t_end"] + 1e-9


def test_the_compiled_loop_does_not_import_the_runner():
    """One direction only: repro.run starts the compiled loop; the loop's shared pieces live in repro.loops."""
    import subprocess
    import sys

    code = "import sys, repro.fast.loop; sys.exit(int('repro.run' in sys.modules))"
    assert subprocess.run([sys.executable, "-c", code]).returncode == 0

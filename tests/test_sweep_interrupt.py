"""A sweep stopped by SIGINT or SIGTERM on its process group: one line, exit 130, no worker traceback (issue 22)."""
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

ROOT = Path(__file__).resolve().parent.parent
SQUAT = ROOT / "configs" / "squat.yaml"


@pytest.mark.parametrize("sig", [signal.SIGINT, pytest.param(signal.SIGTERM, marks=pytest.mark.slow)])
def test_a_signal_to_the_sweeps_process_group_ends_it_in_one_line_with_exit_130(tmp_path, sig):
    out = tmp_path / "sweep"
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    proc = subprocess.Popen([sys.executable, "-m", "repro", "sweep", str(SQUAT), "--grid", "duration=120,121",
                             "--set", "sim.loop=python", "--workers", "2", "--out", str(out)],
                            stderr=subprocess.PIPE, text=True, env=env, cwd=tmp_path, start_new_session=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))  # as a terminal's job
    assert proc.stderr.readline().startswith("read ")
    time.sleep(5.0)  # the workers are up and simulating
    os.killpg(proc.pid, sig)  # what Ctrl-C does: the whole process group
    err = proc.stderr.read()
    assert proc.wait(timeout=120) == 130, err
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert len(lines) == 1 and lines[0].startswith("interrupted:"), err
    table = pd.read_csv(out / "results.csv")
    assert set(table.status) <= {"pending", "ok"} and len(table) == 2

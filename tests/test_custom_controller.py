"""Another controller in the same runner (repro.control.custom): same trace, same checks, named in meta."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from typer.testing import CliRunner

from repro.cli import app
from repro.config import load_config
from repro.control.controller import Command
from repro.control.custom import PAPER, load_factory
from repro.errors import ConfigError
from repro.metrics import ENERGY_RESIDUAL, energy_residual
from repro.run import run_config

ROOT = Path(__file__).resolve().parent.parent
STAND = ROOT / "configs" / "stand_push.yaml"
SHORT = ["duration=0.3"]


class Recorder:
    """A controller for the tests: the paper's, with every tick's reference support recorded."""

    def __init__(self, robot, cfg):
        from repro.control.controller import Controller
        self.inner, self.ticks = Controller(robot, cfg.controller), []

    def compute(self, refs):
        self.ticks.append(refs.support)
        return self.inner.compute(refs)


class NoCompute:
    def __init__(self, robot, cfg):
        pass


class Broken:
    def __init__(self, robot, cfg):
        raise ValueError("no gains given")


def test_naming_the_papers_controller_gives_the_default_trace_byte_for_byte(tmp_path):
    cfg = load_config(STAND, SHORT)
    a = run_config(cfg, tmp_path / "a")
    b = run_config(cfg, tmp_path / "b", controller=PAPER)
    assert (tmp_path / "a" / "trace.csv").read_bytes() == (tmp_path / "b" / "trace.csv").read_bytes()
    assert a.meta["controller"] == b.meta["controller"] == PAPER and a.meta["loop"] == b.meta["loop"]
    # a wrapper that returns the paper's commands changes nothing either: it runs in the Python loop, whose
    # trace with the paper's controller it equals
    python = load_config(STAND, [*SHORT, "sim.loop=python"])
    c = run_config(python, tmp_path / "c", controller=f"{__name__}:Recorder")
    d = run_config(python, tmp_path / "d")
    assert c.meta["loop"] == d.meta["loop"] == "python"
    assert (tmp_path / "c" / "trace.csv").read_bytes() == (tmp_path / "d" / "trace.csv").read_bytes()
    assert c.meta["controller"] == f"{__name__}:Recorder"


def test_joint_pd_baseline_holds_its_posture_through_a_push_with_the_energy_booked(tmp_path):
    cfg = load_config(STAND, ["duration=2.0", "scenario.push_start=1.0", "scenario.push_force=100"])
    res = run_config(cfg, tmp_path / "pd", controller="repro.control.custom:JointPD")
    assert res.status == "ok", res.fall_reason
    tr = pd.read_csv(tmp_path / "pd" / "trace.csv")
    ref_cols = pd.read_csv(ROOT / "data" / "reference" / "squat.csv.gz", nrows=1).columns
    assert list(tr.columns) == list(ref_cols[: len(tr.columns)])  # the same columns, in the same order
    q = tr[[c for c in tr.columns if c.startswith("q_")]].to_numpy()
    # a stiff PD: joints within 0.1 rad of the first tick's posture, before and after the push
    assert np.abs(q - q[0]).max() < 0.1
    # standing still before the push, the knee sags by exactly its torque over K_P (2000 N m/rad)
    still = tr[(tr.t > 0.8) & (tr.t < 1.0)]
    sag = still.q_left_knee_pitch - tr.q_left_knee_pitch.iloc[0]
    assert np.abs(sag + still.tau_left_knee_pitch / 2000.0).max() < 1e-3
    dq = tr[[c for c in tr.columns if c.startswith("dq_")]].to_numpy()
    assert np.abs(dq).max() < 5.0  # no ankle chattering at DART's 30 rad/s limit
    # the knees carry the weight: a bent knee (q > 0) folds under gravity, the PD pushes back (tau < 0)
    assert tr.q_left_knee_pitch.iloc[-1] > tr.q_left_knee_pitch.iloc[0]
    assert tr.tau_left_knee_pitch.iloc[-1] < 0.0
    # the paper's diagnostics are not made up: NaN columns; physics checks still apply
    assert tr.zmp_x_des.isna().all() and tr.qp_fallback.isna().all()
    resid, _, flow = energy_residual(tr)
    assert resid <= ENERGY_RESIDUAL * flow


def test_command_from_torques_fills_diagnostics_with_nan():
    cmd = Command.from_torques([1.0, 2.0])
    assert cmd.tau.tolist() == [1.0, 2.0]
    assert np.isnan(cmd.f_P).all() and np.isnan(cmd.zmp_des).all() and cmd.f_S.shape == (0, 3)


@pytest.mark.parametrize("spec,msg", [
    ("no_colon", "expected MODULE:NAME"),
    ("no_such_module_xyz:Thing", "cannot import no_such_module_xyz"),
    ("repro.control.custom:Nope", "has no callable Nope"),
])
def test_a_controller_that_cannot_be_had_is_a_config_error(spec, msg):
    with pytest.raises(ConfigError, match=msg):
        load_factory(spec)


@pytest.mark.parametrize("spec", ["no_such_module_xyz:Thing", f"{__name__}:NoCompute", f"{__name__}:Broken"])
def test_cli_bad_controller_exits_2_with_one_line_and_writes_nothing(tmp_path, spec):
    out = tmp_path / "out"
    res = CliRunner().invoke(app, ["run", str(STAND), "--out", str(out), "--set", "duration=0.1", "--controller", spec])
    assert res.exit_code == 2, res.output
    lines = [ln for ln in res.output.strip().splitlines() if ln.strip()]
    assert len(lines) == 1 and spec in lines[0]
    assert not out.exists()


def test_cli_runs_the_baseline_and_records_it(tmp_path):
    out = tmp_path / "out"
    res = CliRunner().invoke(app, ["run", str(STAND), "--out", str(out), "--set", "duration=0.2",
                                   "--controller", "repro.control.custom:JointPD"])
    assert res.exit_code == 0, res.output
    assert json.loads((out / "meta.json").read_text())["controller"] == "repro.control.custom:JointPD"

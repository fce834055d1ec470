"""Sole and hands as floating points on one foot (Fig. 4(b), model II), on a short horizon."""
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from repro.config import load_config
from repro.control.controller import Controller
from repro.assess import assess
from repro.model.pose import stand
from repro.model.robot import load_robot
from repro.run import run_config
from repro.scenarios import SCENARIOS
from repro.sim.dart_contact import REST_PENETRATION
from repro.traces import read_meta, read_trace

CONFIG = Path(__file__).resolve().parent.parent / "configs" / "reach_hands.yaml"
SHORT = 3.4  # s: 1.4 s past the start of the sinusoids


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("reach_hands")
    res = run_config(load_config(CONFIG, [f"duration={SHORT}"]), out)
    return res, pd.read_csv(out / "trace.csv"), out


def _scenario_at(t: float):
    cfg = load_config(CONFIG)
    robot = load_robot(cfg.model)
    stand(robot, cfg.initial.knee, sink=REST_PENETRATION)
    sc = SCENARIOS[cfg.scenario.type](cfg, robot)
    sc.start()
    return cfg, robot, sc, sc.references(t)


def test_fig4b_has_4_contact_and_12_floating_points():
    cfg, robot, _, refs = _scenario_at(2.5)
    assert refs.support == ("left",)
    assert sorted(f.body_name for f in refs.floating) == ["left_hand", "right_foot", "right_hand"]
    assert sum(len(f.points_local) for f in refs.floating) == 12  # beta of Fig. 4(b)
    cmd = Controller(robot, cfg.controller).compute(refs)
    assert cmd.f_S.shape == (4, 3) and cmd.f_F.shape == (12, 3)  # alpha = 4; eqs. 15 and 20 see all 12


def test_eq20_includes_the_hands():
    """The yaw moment of eq. 20 changes when only a hand's target moves (the sole's kept)."""
    cfg, robot, sc, refs = _scenario_at(2.5)
    cfg.controller.yaw.heading = False
    c = Controller(robot, cfg.controller)
    base = c.compute(refs).tau_z
    left = next(f for f in refs.floating if f.body_name == "left_hand")
    left.position = left.position + np.array([0.0, 0.05, 0.0])  # m: 4 x 50 N sideways, 0.1-0.2 m in front of the ZMP
    assert abs(c.compute(refs).tau_z - base) > 1.0  # N m


def test_hands_track_on_one_foot(run):
    res, d, _ = run
    assert res.status == "ok", res.fall_reason
    late = d[d.t >= 2.0]
    assert (late.lfoot_contact == 1).all() and (late.rfoot_contact == 0).all()
    e = d[d.t >= 3.0]
    for pre in ("lhand", "rhand"):
        for ax in "xyz":
            assert (e[f"{pre}_{ax}"] - e[f"{pre}_{ax}_des"]).abs().max() < 0.02  # m


def test_hand_columns_and_metrics(run):
    _, d, out = run
    for pre in ("lhand", "rhand"):
        for ax in "xyz":
            assert f"{pre}_{ax}" in d.columns and f"{pre}_{ax}_des" in d.columns
    assert d.lhand_z.iloc[0] > 0.3  # m, hanging hands, not NaN
    a = assess(read_trace(out / "trace.csv"), read_meta(out / "meta.json"))
    names = [m.name for m in a.claims]
    assert "left hand z vs target correlation" in names and "max right hand error" in names
    assert a.claims[0].passed is False  # a 3.4 s run is short of the claim's 12 s

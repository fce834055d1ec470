"""Leg reach on one foot (Figs. 9-10) on a short horizon: lift-off, single support, tracking."""
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from repro.config import load_config
from repro.run import run_config

REACH = Path(__file__).resolve().parent.parent / "configs" / "reach.yaml"


@pytest.fixture(scope="module")
def reach(tmp_path_factory):
    out = tmp_path_factory.mktemp("reach")
    res = run_config(load_config(REACH, ["duration=4.5"]), out)
    return res, pd.read_csv(out / "trace.csv")


def test_balances_on_the_left_foot_with_the_right_lifted(reach):
    res, d = reach
    assert res.status == "ok"
    late = d[d.t >= 2.5]
    assert (late.lfoot_contact == 1).all() and (late.rfoot_contact == 0).all()
    assert (late.rfoot_z > 0.05).all()  # m, the swing sole is up


def test_swing_sole_follows_its_target(reach):
    _, d = reach
    e = d[d.t >= 2.5]
    for ax in "xyz":
        assert np.corrcoef(e[f"rfoot_{ax}"], e[f"swing_{ax}_des"])[0, 1] > 0.9
        assert (e[f"rfoot_{ax}"] - e[f"swing_{ax}_des"]).abs().max() < 0.02  # m


def test_com_is_held_over_the_support_sole(reach):
    _, d = reach
    e = d[d.t >= 2.0]
    assert np.hypot(e.com_x - e.lfoot_x, e.com_y - e.lfoot_y).max() < 0.05  # m

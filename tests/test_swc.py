"""Symmetric walking control (eq. 22): the mirror, the clearance, the exchange, and a short walk."""
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from repro.config import load_config
from repro.control.swc import SupportExchange, clearance, heading_of, limit_step_width, mirror_target
from repro.run import run_config

CONFIGS = Path(__file__).resolve().parent.parent / "configs"


def test_swing_target_mirrors_the_zmp_through_the_com():
    r_C, v_C, r_P = np.array([0.3, 0.02, 0.74]), np.array([0.5, 0.0, 0.0]), np.array([0.25, 0.06])
    target, vel, d = mirror_target(r_C, v_C, r_P, stride=0.15, height=0.08)
    # x_Q = -x_P, y_Q = -y_P relative to the CoM
    np.testing.assert_allclose(target[:2] - r_C[:2], -(r_P - r_C[:2]))
    assert d == pytest.approx(2 * np.hypot(0.05, 0.04))
    np.testing.assert_allclose(vel[:2], 2 * v_C[:2])


def test_clearance_is_linear_and_zero_from_the_stride_on():
    assert clearance(0.0, 0.15, 0.08) == pytest.approx(0.08)
    assert clearance(0.075, 0.15, 0.08) == pytest.approx(0.04)
    assert clearance(0.15, 0.15, 0.08) == 0.0 and clearance(0.3, 0.15, 0.08) == 0.0


def test_heading_distance_ignores_the_lateral_spacing():
    r_C, v_C, r_P = np.array([0.0, 0.0, 0.74]), np.array([0.5, 0.0, 0.0]), np.array([-0.05, 0.05])
    _, _, d_xy = mirror_target(r_C, v_C, r_P, 0.15, 0.08)
    _, _, d_h = mirror_target(r_C, v_C, r_P, 0.15, 0.08, heading=heading_of(v_C))
    assert d_h == pytest.approx(0.10) and d_xy > d_h


def test_exchange_needs_a_lift_off_the_stride_and_the_minimum_time():
    ex = SupportExchange("left", stride=0.15, min_swing_time=0.1)
    assert not ex.update(0.01, 0.2, True)  # still on the ground since the start: not a touchdown
    assert not ex.update(0.02, 0.05, False)  # lift-off
    assert not ex.update(0.05, 0.2, True)  # too soon after the last exchange
    assert not ex.update(0.12, 0.1, True)  # down but short of the stride
    assert ex.update(0.13, 0.15, True) and ex.stance == "right" and ex.touchdowns == 1
    assert not ex.update(0.14, 0.16, True)  # the new swing foot is still down: no exchange back


def test_step_width_band():
    out = limit_step_width(np.array([0.1, -0.30, 0.0]), np.array([0.0, 0.05, 0.0]), -1.0, 0.08, 0.11)
    assert out[1] == pytest.approx(0.05 - 0.11)


@pytest.fixture(scope="module")
def walk(tmp_path_factory):
    out = tmp_path_factory.mktemp("walk")
    res = run_config(load_config(CONFIGS / "push_walking.yaml", ["duration=3.8"]), out)  # before the first push
    return res, pd.read_csv(out / "trace.csv")


def test_walking_until_the_first_push(walk):
    res, d = walk
    assert res.status == "ok", res.fall_reason
    assert d.touchdowns.iloc[-1] >= 10
    assert d.com_x.iloc[-1] > 1.4  # m walked forward
    assert 0.4 <= d.com_vx.mean() <= 0.6  # m/s, the band for push walking before the first push
    # the supports alternate and, once the start-up steps are over, the stance sole stays flat
    assert set(np.unique(d.stance)) == {0.0, 1.0}
    late = d[d.t > 2.0]
    stance_roll = np.where(late.stance == 0, late.lfoot_roll, late.rfoot_roll)
    assert np.abs(stance_roll).max() < 0.08  # rad; measured 0.060 rad after 2 s (33 % margin)


def test_once_settled_the_swing_sole_lands_on_the_stride(walk):
    _, d = walk
    ex = d.index[(d.touchdowns.diff() > 0) & (d.t > 2.2)]  # after the start-up steps (measured: ~2 s)
    d_before = d.d_xy.shift(1)[ex]
    # m: with the passive ankle damping of the shipped config every other landing is 4-6 cm late
    # (measured 0.146-0.159 and 0.195-0.208 m alternately; docs/walking.md): the bounds are the
    # measured extremes with 5-7 mm margin; an exchange before the stride or a sole that never lands fails
    assert len(d_before) >= 4 and d_before.between(0.14, 0.215).all()
    # where the sole lands: at the touchdown on its eq. 22 target (measured up to 1.9 cm away over
    # 1-3.8 s) and ahead of the stance sole by about the stride (measured 0.114-0.150 m)
    for i in ex:
        now, before = d.loc[i], d.loc[i - 1]
        new, old = ("lfoot", "rfoot") if now.stance == 0 else ("rfoot", "lfoot")
        assert np.hypot(before[f"{new}_x"] - before.swing_x_des, before[f"{new}_y"] - before.swing_y_des) < 0.025
        assert 0.10 < now[f"{new}_x"] - now[f"{old}_x"] < 0.165

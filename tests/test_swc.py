"""Symmetric walking control (eq. 22): the mirror, the clearance, the exchange, and a short walk."""
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from repro.config import load_config
from repro.control import swc
from repro.control.rotations import body_point, body_points_into
from repro.control.swc import clearance, exchange_rule, heading_of, limit_step_width, mirror_target
from repro.control.swing import translated_targets_into
from repro.model.pose import stand
from repro.model.robot import SIDES, load_robot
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
    # exchange_rule(airborne, d_xy, stride, time since the last exchange, min_swing_time, swing in contact)
    assert exchange_rule(False, 0.2, 0.15, 0.01, 0.1, True) == (False, False)  # on the ground since the start: no touchdown
    assert exchange_rule(False, 0.05, 0.15, 0.02, 0.1, False) == (False, True)  # lift-off
    assert exchange_rule(True, 0.2, 0.15, 0.05, 0.1, True) == (False, True)  # too soon after the last exchange
    assert exchange_rule(True, 0.1, 0.15, 0.12, 0.1, True) == (False, True)  # down but short of the stride
    assert exchange_rule(True, 0.15, 0.15, 0.13, 0.1, True) == (True, False)  # touchdown: the exchange
    assert exchange_rule(False, 0.16, 0.15, 0.01, 0.1, True) == (False, False)  # the new swing foot still down: no exchange back


def test_step_width_band():
    out = limit_step_width(np.array([0.1, -0.30, 0.0]), np.array([0.0, 0.05, 0.0]), -1.0, 0.08, 0.11)
    assert out[1] == pytest.approx(0.05 - 0.11)


def _random_transform(rng):
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = q, rng.normal(size=3)
    return T


def test_compiled_sole_points_are_numpys_products_bit_for_bit():
    """The walking tick's sole points (``body_points_into``, ``body_point``) give the bits of numpy's product
    ``P @ T[:3, :3].T + T[:3, 3]`` (``Robot.points_world``; OpenBLAS's dgemm, and dgemv for one row): on random
    rotations for 2-16 rows, row- and column-major T, and for one row on DART's column-major T (written as
    three fused products, as dgemm sums them, it differs from numpy's one-row product in about 1 of 6 cases)."""
    rng = np.random.default_rng(7)
    for n in range(2, 17):
        for _ in range(300):
            T = _random_transform(rng)
            P, out = rng.normal(size=(n, 3)) * 0.1, np.zeros((n, 3))
            for layout in (T, np.asfortranarray(T)):
                body_points_into(layout, P, n, out)
                assert np.array_equal(out, P @ layout[:3, :3].T + layout[:3, 3])
    for _ in range(3000):
        T, c = np.asfortranarray(_random_transform(rng)), rng.normal(size=3) * 0.1
        assert np.array(body_point(T, c)).tolist() == (c[None] @ T[:3, :3].T + T[:3, 3])[0].tolist()
    # DART's own transforms (column-major) of the soles of a posed robot, and Robot.points_world, which calls them
    cfg = load_config(CONFIGS / "push_walking.yaml")
    robot = load_robot(cfg.model)
    stand(robot, 0.4, sink=0.001, feet_y=0.06, feet_x=(0.05, -0.05))
    for side in SIDES:
        foot = robot.feet[side]
        T = robot.world_transform(foot.body)
        assert T.flags.f_contiguous
        for P in (foot.corners_local, foot.centre_local[None], np.vstack([foot.centre_local[None], foot.corners_local])):
            assert np.array_equal(robot.points_world(foot.body, P), P @ T[:3, :3].T + T[:3, 3])


def _tick_inputs(zmp, *, d_stride=0.15, contact=False, airborne=True, t=1.0):
    """swc_tick on two level soles 0.1 m apart (left stance at x = 0, right swing at x = -0.2), the CoM at x = 0.05."""
    corners = np.array([[[-0.1, -0.05, 0.0], [0.1, -0.05, 0.0], [0.1, 0.05, 0.0], [-0.1, 0.05, 0.0]]] * 2)
    centres = np.zeros((2, 3))
    Tl, Tr = np.asfortranarray(np.eye(4)), np.asfortranarray(np.eye(4))
    Tl[:3, 3], Tr[:3, 3] = (0.0, 0.05, 0.0), (-0.2, -0.05, 0.0)
    par = np.zeros(1, dtype=swc.SWC_PAR)
    par["stride"], par["landing"], par["clearance"], par["com_height"] = d_stride, 1.0, 0.05, 0.74
    state = np.array([(0, airborne, 0, 0.0)], dtype=swc.SWC_STATE)
    bufs = np.zeros((4, 3)), np.zeros((4, 2)), np.zeros((4, 2)), np.zeros((8, 2))
    out = swc.swc_tick(np.array([0.05, 0.0, 0.74]), np.array([0.5, 0.0, 0.0]), Tl, Tr, np.zeros(6), np.zeros(6), corners,
                       centres, np.asarray(zmp, dtype=float), True, contact, t, par, state, *bufs)
    return out, state[0]


def test_walking_tick_mirrors_the_truncated_zmp_and_exchanges_at_touchdown():
    """swc_tick (the walking scenario's tick): eq. 22's target is 2 r_C - r_P with r_P the last ZMP projected onto
    the stance sole; its clearance follows d_xy on the swing sole; the support changes at a touchdown past the
    stride, and a sole still down after the exchange does not change it back."""
    (tx, ty, tz, ux, uy, uz, d_xy, stance, n), state = _tick_inputs([0.02, 0.01])  # inside the sole: r_P is the ZMP
    assert [tx, ty] == pytest.approx([2 * 0.05 - 0.02, 2 * 0.0 - 0.01])
    d = np.hypot(-0.2 - 0.02, -0.05 - 0.01)  # the swing sole's centre from r_P
    assert d_xy == pytest.approx(d) and tz == 0.0  # past the stride: no clearance
    assert [ux, uy] == pytest.approx([1.0, 0.0]) and stance == 0 and n == 0
    out, _ = _tick_inputs([0.3, 0.01])  # beyond the toe (x = 0.1): projected onto the sole's edge
    assert out[0] == pytest.approx(2 * 0.05 - 0.1)
    out, _ = _tick_inputs([0.02, 0.01], d_stride=0.5)  # short of the stride: the clearance of eq. 22's third row
    assert out[2] == pytest.approx(0.05 * (1 - d / 0.5))
    out, state = _tick_inputs([0.02, 0.01], contact=True)  # down, airborne since the exchange, past the stride
    assert out[7:] == (1, 1) and state.tolist() == (1, False, 1, 1.0)  # right stance, one touchdown, at 1 s
    # r_P is now the CoM projected onto the new stance sole (the last ZMP was the old sole's): (-0.1, 0.0), its toe
    # and inner edge
    assert out[:2] == pytest.approx((2 * 0.05 + 0.1, 0.0))
    out, state = _tick_inputs([0.02, 0.01], contact=True, airborne=False)  # never lifted off: no exchange
    assert out[7:] == (0, 0) and state.tolist() == (0, False, 0, 0.0)
    out, state = _tick_inputs([0.02, 0.01], contact=False, airborne=False)  # lift-off
    assert state["airborne"] and out[7:] == (0, 0)


def _mirror_target_arrays(r_C, v_C, r_P, stride, height, r_Q=None, v_Q=None, heading=None):
    """eq. 22 on numpy arrays, as repro.control.swc had it before its float form (the bits to keep)."""
    if r_Q is None:
        rel, vrel = 2.0 * (r_C[:2] - r_P[:2]), 2.0 * v_C[:2]
    else:
        rel, vrel = r_Q[:2] - r_P[:2], v_Q[:2]
    if heading is not None:
        rel, vrel = heading * float(rel @ heading), heading * float(vrel @ heading)
    d = float(np.linalg.norm(rel))
    target = np.array([2 * r_C[0] - r_P[0], 2 * r_C[1] - r_P[1], clearance(d, stride, height)])
    dd = float(rel @ vrel) / d if d > 1e-9 else 0.0
    dz = -height / stride * dd if d < stride else 0.0
    return target, np.array([2 * v_C[0], 2 * v_C[1], dz]), d


@pytest.mark.parametrize("seed", range(5))
def test_float_forms_give_the_array_formulation_bit_for_bit(seed):
    """mirror_target, heading_of and limit_step_width on Python floats equal the numpy-array formulas they
    replace exactly (same operations in the same order), on 400 random states per seed: the walking traces
    stay the same bytes (docs/performance.md)."""
    r = np.random.default_rng(seed)
    for _ in range(400):
        r_C, v_C, r_Q, v_Q = (r.normal(0, 0.5, 3) for _ in range(4))
        r_P = r.normal(0, 0.5, 2)
        v = r.normal(0, 0.5, 3)
        n = float(np.linalg.norm(v[:2]))
        h_ref = v[:2] / n if n > 0.05 else np.array([1.0, 0.0])
        h = heading_of(v)
        assert h == tuple(h_ref.tolist())
        stride, height = r.uniform(0.1, 0.3), r.uniform(0.02, 0.1)
        for args in ((), (r_Q, v_Q)):
            for heading in (None, h):
                got = mirror_target(r_C, v_C, r_P, stride, height, *args, heading=heading)
                want = _mirror_target_arrays(r_C, v_C, r_P, stride, height, *args,
                                             heading=None if heading is None else h_ref)
                assert got[0] == tuple(want[0].tolist()) and got[1] == tuple(want[1].tolist()) and got[2] == want[2]
        side, lo, hi = r.choice([-1.0, 1.0]), r.uniform(0.0, 0.1), r.uniform(0.1, 0.2)
        out = np.array(r_Q, dtype=float)
        out[1] = r_C[1] + side * float(np.clip(side * (out[1] - r_C[1]), lo, hi))
        assert limit_step_width(r_Q, r_C, side, lo, hi) == tuple(out.tolist())


def test_swing_sole_targets_are_numpys_broadcast_bit_for_bit():
    """translated_targets_into (the walking references' floating points) equals np.add(offsets, target) and the target
    velocity broadcast to every point, the arrays the references built before it."""
    r = np.random.default_rng(21)
    for _ in range(500):
        offsets, target, vel = r.normal(0, 0.1, (4, 3)), tuple(r.normal(0, 1, 3)), tuple(r.normal(0, 1, 3))
        if r.random() < 0.2:
            offsets[r.integers(4), r.integers(3)], target = -0.0, (-0.0, target[1], np.nan)
        position, velocity = np.full((4, 3), np.inf), np.full((4, 3), np.inf)
        translated_targets_into(offsets, *target, *vel, position, velocity)
        want = np.empty((4, 3))
        want[:] = vel
        assert position.tobytes() == np.add(offsets, target).tobytes() and velocity.tobytes() == want.tobytes()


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

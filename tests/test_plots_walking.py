"""Figs. 11-12 (walking): push and footprint extraction on made-up traces with known answers, and
the figures from a synthetic walking trace (no simulation: every CONTRACT column, the pushes as
boxes averaged over the log period exactly as repro.run logs them, steps at known times).
"""
from __future__ import annotations

import struct
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from repro.errors import ReproError
from repro.model.kinematics import body_positions
from repro.model.robot import load_robot
from repro.scenarios import figures

FIGURES = figures()
from repro.plots.walking import (CONTACT_MIN_HOLD, Push, fig11_push_walking, fig11_push_walking_frames,
                                 fig12_speed_walking, figures_push_walking, figures_speed_walking,
                                 push_intervals, step_velocities, touchdowns)
from repro.traces import BASE_COLUMNS, trace_columns, write_meta, write_trace

REPO = Path(__file__).resolve().parent.parent
DT = 0.005  # s, log period of the synthetic traces (and of configs/push_walking.yaml)
EXCHANGE_TOL = 0.02  # s: the controller exchanges once the sole is within touchdown_height (1 cm) of the
# ground, the contact flag rises when a corner touches; at our gait's descent rates that is 1-2 log periods
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
# (start s, duration s, force N): the paper's Fig. 11 sequence, starts off the row grid
PUSHES = [(2.0013, 0.1, (-1500.0, 0.0)), (3.5027, 0.1, (1500.0, 0.0)), (5.0, 0.1, (0.0, -1000.0)),
          (6.2031, 0.1, (0.0, 1000.0)), (7.4004, 0.1, (0.0, -500.0))]
STEP = 0.5  # s between touchdowns of alternate feet
SPEED = 0.5  # m/s


def png_size(path: Path) -> tuple[int, int]:
    """(width, height) in pixels from a PNG's IHDR chunk; fails unless the file is a PNG."""
    head = path.read_bytes()[:24]
    assert head[:8] == PNG_SIGNATURE and head[12:16] == b"IHDR", f"{path}: not a PNG"
    return struct.unpack(">II", head[16:24])


def box_means(t: np.ndarray, pushes, dt: float) -> np.ndarray:
    """n x 3 push columns: each row the mean of the box forces over (t - dt, t], as the logger writes them."""
    out = np.zeros((len(t), 3))
    for start, duration, (fx, fy) in pushes:
        overlap = np.clip(np.minimum(t, start + duration) - np.maximum(t - dt, start), 0.0, None)
        out[:, :2] += np.outer(overlap / dt, [fx, fy])
    return out


def synthetic_walk(t_end: float = 8.0, pushes=PUSHES, speed_des=float("nan")):
    """A walking trace: CoM at SPEED m/s, alternate touchdowns every STEP s (right first at 0.5 s),
    one chattering touchdown and one short bounce mid-swing; the robot upright on bent knees.

    Returns (trace, footprints) with footprints = [(side, t, x, y, yaw)] of the touchdowns.
    """
    robot = load_robot("model_i")
    t = np.round(np.arange(0.0, t_end + DT / 2, DT), 10)
    n = len(t)
    df = pd.DataFrame(0.0, index=range(n), columns=trace_columns(robot.joint_names, ["stance", "touchdowns"]))
    df["t"] = t
    q = np.zeros(robot.n_joints)
    for side in ("left", "right"):
        q[robot.joint_index(f"{side}_hip_pitch")], q[robot.joint_index(f"{side}_knee_pitch")] = -0.3, 0.6
        q[robot.joint_index(f"{side}_ankle_pitch")] = -0.3
    sole_z = body_positions(robot, [0, 0, 0, 1, 0, 0, 0], q)["left_sole"][2]
    for j, name in enumerate(robot.joint_names):
        df["q_" + name] = q[j]
    df["com_x"], df["com_y"] = SPEED * t, 0.03 * np.sin(np.pi * t / STEP)
    df["com_vx"] = SPEED + 0.05 * np.sin(2 * np.pi * t / STEP)
    df["com_vy"] = 0.03 * np.pi / STEP * np.cos(np.pi * t / STEP)
    df["com_z"], df["com_vx_des"] = 0.74, speed_des
    df["base_x"], df["base_y"], df["base_z"], df["base_qw"] = df["com_x"], df["com_y"], -sole_z, 1.0
    df["zmp_x"] = df["zmp_x_des"] = df["com_x"]
    df["zmp_y"] = df["zmp_y_des"] = df["com_y"]
    df["torso_roll"], df["torso_pitch"] = 0.02 * np.sin(np.pi * t / STEP), 0.01 * np.cos(2 * np.pi * t / STEP)
    df["torso_yaw"] = 0.005 * t
    df[["push_x", "push_y", "push_z"]] = box_means(t, pushes, DT)
    prints = []
    for side, s, first in (("left", "l", 1.0), ("right", "r", 0.5)):
        y0 = 0.09 if side == "left" else -0.09
        contact = np.zeros(n)
        x = np.zeros(n)
        yaw = np.zeros(n)
        tds = np.arange(first, t_end - 0.2, 2 * STEP)
        spots = [(0.0, 0.0, 0.0)] + [(td, SPEED * td + 0.05, 0.02 * k) for k, td in enumerate(tds, 1)]
        for k, (td, xk, yk) in enumerate(spots):
            t_next = tds[k] if k < len(tds) else np.inf
            lift = t_next - STEP + 0.1  # lifted 0.1 s after the other foot's touchdown
            on = (t >= td) & (t < lift)
            contact[on] = 1.0
            x[t >= td], yaw[t >= td] = xk, yk
            if td > 0:
                prints.append((side, td, xk, y0, yk))
        df[f"{s}foot_x"], df[f"{s}foot_y"], df[f"{s}foot_yaw"], df[f"{s}foot_contact"] = x, y0, yaw, contact
    i = int(round(1.5 / DT))  # the right touchdown at 1.5 s chatters: 1, 0, 1
    df.loc[i + 1, "rfoot_contact"] = 0.0
    i = int(round(2.3 / DT))  # the right foot, in swing, grazes the ground for 2 rows
    df.loc[i:i + 1, "rfoot_contact"] = 1.0
    df["stance"] = 0.0
    return df, sorted(prints, key=lambda p: p[1])


def write_run(folder: Path, df: pd.DataFrame, name: str = "push_walking") -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    write_trace(folder / "trace.csv", list(df.columns), df.to_numpy())
    write_meta(folder / "meta.json", {"status": "ok", "t_end": float(df["t"].iloc[-1]), "log_period": DT,
                                      "model": {"path": "repro/model/model_i.urdf"},
                                      "config": {"name": name, "model": "model_i", "scenario": {"type": "walking"}}})
    return folder


@pytest.fixture(scope="module")
def walk():
    return synthetic_walk()


@pytest.fixture(scope="module")
def push_run(walk, tmp_path_factory) -> Path:
    return write_run(tmp_path_factory.mktemp("push_walking"), walk[0])


@pytest.fixture(scope="module")
def speed_run(tmp_path_factory) -> Path:
    df, _ = synthetic_walk(t_end=8.0, pushes=[(4.0, 0.1, (-1500.0, 0.0))], speed_des=1.0)
    return write_run(tmp_path_factory.mktemp("speed_walking"), df, "speed_walking")


# --- pushes ------------------------------------------------------------------------------------

def test_push_boxes_are_recovered_from_period_means():
    t = np.round(np.arange(0.0, 8.0 + DT / 2, DT), 10)
    found = push_intervals(t, box_means(t, PUSHES, DT)[:, :2], DT)
    assert len(found) == len(PUSHES)
    for p, (start, duration, force) in zip(found, PUSHES):
        assert p.start == pytest.approx(start, abs=1e-9)
        assert p.duration == pytest.approx(duration, abs=1e-9)
        np.testing.assert_allclose(p.force, force, atol=1e-9)
    assert [p.label() for p in found] == ["1500 N from front", "1500 N from back", "1000 N from left",
                                          "1000 N from right", "500 N from left"]


def test_push_directions_name_where_the_pusher_stands():
    assert Push(0, 0.1, (-1500.0, 0.0)).direction == "front"  # Fig. 12's "-1500 N"
    assert Push(0, 0.1, (0.0, 800.0)).direction == "right"  # pointing to +y (left): pushed from the right
    assert Push(0, 0.1, (300.0, 300.0)).direction == "back-right"
    assert Push(0, 0.1, (-300.0, -300.0)).direction == "front-left"
    assert Push(0, 0.1, (0.0, -1.0)).lateral and not Push(0, 0.1, (2.0, -1.0)).lateral
    assert Push(0, 0.1, (600.0, 800.0)).magnitude == pytest.approx(1000.0, abs=1e-12)


def test_no_push_gives_no_interval():
    t = np.arange(0.0, 1.0, DT)
    assert push_intervals(t, np.zeros((len(t), 2)), DT) == []


def test_push_on_the_row_grid_has_its_exact_start_and_duration():
    t = np.round(np.arange(0.0, 3.0 + DT / 2, DT), 10)
    (p,) = push_intervals(t, box_means(t, [(1.0, 0.25, (0.0, 200.0))], DT)[:, :2], DT)
    assert (p.start, p.duration) == (pytest.approx(1.0, abs=1e-12), pytest.approx(0.25, abs=1e-12))
    np.testing.assert_allclose(p.force, (0.0, 200.0), atol=1e-9)


# --- footprints --------------------------------------------------------------------------------

def test_touchdowns_are_found_at_their_times_and_places(walk):
    df, expected = walk
    found = [p for p in touchdowns(df, DT) if not p.initial]
    assert [(p.side, round(p.t, 9)) for p in found] == [(s, round(td, 9)) for s, td, *_ in expected]
    for p, (_, _, x, y, yaw) in zip(found, expected):
        assert (p.x, p.y, p.yaw) == (pytest.approx(x, abs=1e-9), pytest.approx(y, abs=1e-9), pytest.approx(yaw, abs=1e-9))


def test_initial_contacts_are_footprints_and_bounces_are_not_steps(walk):
    df, expected = walk
    prints = touchdowns(df, DT)
    initial = [p for p in prints if p.initial]
    assert sorted(p.side for p in initial) == ["left", "right"] and all(p.t == 0.0 for p in initial)
    assert len(prints) == len(expected) + 2  # neither the chatter at 1.5 s nor the graze at 2.3 s is a step
    blip = df["rfoot_contact"].copy()
    blip[:] = 0.0
    blip.iloc[100:100 + int(round(CONTACT_MIN_HOLD / DT))] = 1.0  # exactly the shortest contact kept
    short = df.assign(rfoot_contact=blip, lfoot_contact=0.0)
    assert [(p.side, p.t) for p in touchdowns(short, DT)] == [("right", pytest.approx(0.5))]


def test_step_velocities_are_the_com_speed_between_touchdowns(walk):
    df, _ = walk
    t_mid, v = step_velocities(df, touchdowns(df, DT))
    assert len(v) >= 10
    np.testing.assert_allclose(v, SPEED, atol=1e-9)  # com_x = SPEED t exactly
    np.testing.assert_allclose(np.diff(t_mid), STEP, atol=1e-9)


# --- figures -----------------------------------------------------------------------------------

def test_walking_figures_are_registered():
    assert FIGURES["push_walking"] is figures_push_walking
    assert FIGURES["speed_walking"] is figures_speed_walking


def test_walking_figures_are_written_as_pngs(push_run, speed_run, tmp_path):
    written = figures_push_walking(push_run, tmp_path) + figures_speed_walking(speed_run, tmp_path)
    assert sorted(p.name for p in written) == ["fig11_push_walking.png", "fig11_push_walking_frames.png",
                                               "fig12_speed_walking.png"]
    w, h = png_size(tmp_path / "fig11_push_walking.png")
    assert 1900 <= w <= 2400 and h > w / 2  # full page width, three panels
    w, h = png_size(tmp_path / "fig11_push_walking_frames.png")
    assert 1900 <= w <= 2400 and w / 2 < h < w  # full page width, two rows (front/back, lateral)
    w, h = png_size(tmp_path / "fig12_speed_walking.png")
    assert 900 <= w <= 1400 and h < w  # one column
    assert not list(tmp_path.glob(".*.tmp"))


def test_the_printed_configs_get_the_same_figures_under_their_own_names(push_run, speed_run, tmp_path):
    written = FIGURES["push_walking_printed"](push_run, tmp_path) + FIGURES["speed_walking_printed"](speed_run, tmp_path)
    assert sorted(p.name for p in written) == ["fig11_push_walking_printed.png", "fig11_push_walking_printed_frames.png",
                                               "fig12_speed_walking_printed.png"]
    assert not (tmp_path / "fig11_push_walking.png").exists()  # the stepping layer's figures are not overwritten


def test_a_run_that_fell_before_its_first_push_gets_frames_of_its_fall(walk, tmp_path):
    """The printed SWC falls before any push: its frames figure shows the last 1.1 s instead of failing."""
    df = walk[0][walk[0].t <= 1.3].copy()
    df[["push_x", "push_y", "push_z"]] = 0.0
    run = write_run(tmp_path / "run", df, "push_walking_printed")
    meta = {"status": "fell", "t_end": 1.3, "log_period": DT, "model": {"path": "repro/model/model_i.urdf"},
            "config": {"name": "push_walking_printed", "model": "model_i",
                       "scenario": {"type": "walking", "pushes": [{"start": 4.0, "duration": 0.1, "force": [-1500.0, 0.0, 0.0]}]}}}
    write_meta(run / "meta.json", meta)
    (path,) = fig11_push_walking_frames(run, tmp_path, suffix="_printed")
    assert path.name == "fig11_push_walking_printed_frames.png" and png_size(path)[0] > 0
    meta["status"] = "ok"  # a run that walked without any push seen is still a bad input for this figure
    write_meta(run / "meta.json", meta)
    with pytest.raises(ReproError, match="no push"):
        fig11_push_walking_frames(run, tmp_path)


def test_walking_figures_are_not_blank_and_show_the_pushes(push_run, speed_run, tmp_path):
    import matplotlib.image as mpimg

    paths = fig11_push_walking(push_run, tmp_path) + fig11_push_walking_frames(push_run, tmp_path)
    for path in paths + fig12_speed_walking(speed_run, tmp_path):
        img = mpimg.imread(path)[..., :3]
        dark = (img.mean(axis=2) < 0.3).mean()
        assert 0.003 < dark < 0.3, f"{path.name}: {dark:.3%} dark pixels"
        red = ((img[..., 0] > 0.7) & (img[..., 1] < 0.4) & (img[..., 2] < 0.4)).mean()
        assert red > 1e-4, f"{path.name}: no red (push labels and arrows, desired values)"
        shade = ((np.abs(img - [1.0, 228 / 255, 225 / 255]).max(axis=2)) < 0.02).mean()  # mistyrose
        if path.name != "fig11_push_walking_frames.png":
            assert shade > 1e-3, f"{path.name}: push intervals not shaded"


def test_walking_figures_are_deterministic(push_run, tmp_path):
    for fig in (fig11_push_walking, fig11_push_walking_frames):
        assert fig(push_run, tmp_path / "a")[0].read_bytes() == fig(push_run, tmp_path / "b")[0].read_bytes()


def test_frames_of_a_run_without_pushes_are_a_one_line_error(tmp_path):
    df, _ = synthetic_walk(t_end=2.0, pushes=[])
    run = write_run(tmp_path / "run", df)
    with pytest.raises(ReproError, match="no push"):
        fig11_push_walking_frames(run, tmp_path / "out")


def test_synthetic_trace_has_every_contract_column(walk):
    assert set(BASE_COLUMNS) <= set(walk[0].columns)


# --- a real walking run ------------------------------------------------------------------------

@pytest.fixture(scope="module")
def real_run(tmp_path_factory) -> Path:
    """3.4 s of configs/push_walking.yaml (about 8 s wall) with its first push moved to 3.2 s."""
    from repro.config import load_config
    from repro.run import run_config

    out = tmp_path_factory.mktemp("push_walking_real")
    run_config(load_config(REPO / "configs" / "push_walking.yaml", ["duration=3.4", "scenario.pushes.0.start=3.2"]), out)
    return out



def test_footprints_match_the_controllers_support_exchanges(real_run):
    from repro.plots.common import read_run

    run = read_run(real_run)
    # between the start-up steps (a stance sole may bounce off once in the first 1.5 s) and the push
    df = run.trace[(run.t > 1.6) & (run.t < 3.2)]
    i = np.flatnonzero(np.diff(df["touchdowns"].to_numpy()) > 0) + 1
    exchanges = [(("left", "right")[int(df["stance"].iloc[k])], df["t"].iloc[k]) for k in i]
    assert len(exchanges) >= 4  # a step every ~0.25 s
    # an exchange may come a few ms before the sole's contact flag (touchdown_height), so a footprint
    # and its exchange can fall on either side of the window's edges: match within EXCHANGE_TOL
    prints = [p for p in touchdowns(run.trace, DT) if not p.initial]  # the whole run: no contact cut at the edges
    inner = [p for p in prints if 1.6 + EXCHANGE_TOL < p.t < 3.2 - EXCHANGE_TOL]
    assert len(inner) >= len(exchanges) - 2
    for p in inner:
        assert any(p.side == side and abs(p.t - t) <= EXCHANGE_TOL + 1e-9 for side, t in exchanges), (p, exchanges)
    for side, t in exchanges:
        if 1.6 + EXCHANGE_TOL < t < 3.2 - EXCHANGE_TOL:
            assert any(p.side == side and abs(p.t - t) <= EXCHANGE_TOL + 1e-9 for p in prints), (side, t, prints)


def test_the_logged_push_is_recovered_from_a_real_run(real_run):
    from repro.plots.common import read_run

    run = read_run(real_run)
    pushes = push_intervals(run.t, run.trace[["push_x", "push_y"]].to_numpy(), DT)
    assert run.t[-1] > 3.3  # the whole push was logged (a fall takes longer than 0.1 s)
    (p,) = pushes
    physics_step = run.meta["physics_step"]  # the force is applied from the first physics step at or after its start
    assert p.start == pytest.approx(3.2, abs=physics_step) and p.duration == pytest.approx(0.1, abs=physics_step)
    assert p.label() == "1500 N from front"


def test_figures_of_a_real_run(real_run, tmp_path):
    written = figures_push_walking(real_run, tmp_path)
    assert [png_size(p)[0] > 500 for p in written] == [True, True]

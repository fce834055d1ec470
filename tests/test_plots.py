"""The plotting layer: figures from a real (short) squat run, and the kinematics they draw with.

One 0.5 s squat run per module (about 1 s wall) feeds every test here.
"""
from __future__ import annotations

import struct
from pathlib import Path

import numpy as np
import pytest

from repro.config import load_config
from repro.control.rotations import matrix_from_rpy, quaternion_from_matrix
from repro.errors import ReproError
from repro.model.kinematics import body_positions, rotation_vector_from_quaternion, set_configuration, skeleton_segments
from repro.model.robot import load_robot
from repro.scenarios import figures

FIGURES = figures()
from repro.plots.common import read_run
from repro.plots.squat import fig6_squat_frames, fig7_squat
from repro.plots.stick import BASE_POSE_COLUMNS
from repro.run import run_config

REPO = Path(__file__).resolve().parent.parent
POSITION_TOL = 1e-6  # m: the trace stores 10 significant digits, so ~1e-9 m is expected
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("squat_run")
    res = run_config(load_config(REPO / "configs" / "squat.yaml", ["duration=0.5"]), out)
    assert res.status == "ok"
    return out


@pytest.fixture(scope="module")
def robot():
    return load_robot("model_i")


def png_size(path: Path) -> tuple[int, int]:
    """(width, height) in pixels from a PNG's IHDR chunk; fails unless the file is a PNG."""
    head = path.read_bytes()[:24]
    assert head[:8] == PNG_SIGNATURE, f"{path}: not a PNG"
    assert head[12:16] == b"IHDR"
    return struct.unpack(">II", head[16:24])


def rodrigues(w: np.ndarray) -> np.ndarray:
    """exp([w]x): the rotation matrix of a rotation vector w (rad)."""
    a = np.linalg.norm(w)
    K = np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]]) / a
    return np.eye(3) + np.sin(a) * K + (1 - np.cos(a)) * K @ K


# --- kinematics (repro.model.kinematics) --------------------------------------------------------

def test_rotation_vector_reproduces_the_quaternion_rotation():
    rng = np.random.default_rng(0)
    for _ in range(10):
        R = matrix_from_rpy(rng.uniform(-np.pi, np.pi, 3) * np.array([1, 0.49, 1]))
        q = quaternion_from_matrix(R)
        for sign in (1.0, -1.0):  # q and -q are the same rotation
            w = rotation_vector_from_quaternion(sign * q)
            assert np.linalg.norm(w) <= np.pi + 1e-12
            np.testing.assert_allclose(rodrigues(w), R, atol=1e-12)


def test_rotation_vector_of_a_known_rotation():
    a = 0.7  # rad about the axis (0, 0.6, 0.8)
    n = np.array([0.0, 0.6, 0.8])
    q = np.concatenate([[np.cos(a / 2)], np.sin(a / 2) * n])
    np.testing.assert_allclose(rotation_vector_from_quaternion(q), a * n, atol=1e-15)
    np.testing.assert_allclose(rotation_vector_from_quaternion([1.0, 0, 0, 0]), np.zeros(3), atol=0)


def test_free_joint_coordinates_reproduce_the_pelvis_world_transform(robot):
    rng = np.random.default_rng(1)
    for _ in range(10):
        R = matrix_from_rpy(rng.uniform(-1.0, 1.0, 3))
        pose = np.concatenate([rng.uniform(-1.0, 1.0, 3), quaternion_from_matrix(R)])
        set_configuration(robot, pose, rng.uniform(-0.3, 0.3, robot.n_joints))
        T = robot.skel.getBodyNode("pelvis").getWorldTransform()
        np.testing.assert_allclose(np.asarray(T.translation()), pose[:3], atol=1e-12)
        np.testing.assert_allclose(np.asarray(T.rotation()), R, atol=1e-12)


def test_trace_rows_reproduce_the_logged_soles_pelvis_and_com(run_dir, robot):
    run = read_run(run_dir)
    q_cols = ["q_" + n for n in robot.joint_names]
    for _, row in run.trace.iterrows():
        P = body_positions(robot, row[BASE_POSE_COLUMNS].to_numpy(float), row[q_cols].to_numpy(float))
        for side, s in (("left", "l"), ("right", "r")):
            np.testing.assert_allclose(P[f"{side}_sole"], row[[f"{s}foot_x", f"{s}foot_y", f"{s}foot_z"]].to_numpy(float),
                                       atol=POSITION_TOL, rtol=0)
        np.testing.assert_allclose(P["pelvis"], row[["base_x", "base_y", "base_z"]].to_numpy(float), atol=POSITION_TOL, rtol=0)
        np.testing.assert_allclose(P["com"], row[["com_x", "com_y", "com_z"]].to_numpy(float), atol=POSITION_TOL, rtol=0)


def test_segment_lengths_do_not_depend_on_the_configuration(robot):
    """Thigh and shank are 0.32 m in model_i.urdf (hip to knee, knee to ankle) in any pose."""
    rng = np.random.default_rng(2)
    pairs = skeleton_segments(robot)
    for _ in range(5):
        pose = np.concatenate([rng.uniform(-1, 1, 3), quaternion_from_matrix(matrix_from_rpy(rng.uniform(-1, 1, 3)))])
        P = body_positions(robot, pose, rng.uniform(-0.5, 0.5, robot.n_joints))
        assert all(a in P and b in P for a, b in pairs)
        for side in ("left", "right"):
            assert np.linalg.norm(P[f"{side}_shank"] - P[f"{side}_thigh"]) == pytest.approx(0.32, abs=1e-12)
            assert np.linalg.norm(P[f"{side}_ankle_yaw_link"] - P[f"{side}_shank"]) == pytest.approx(0.32, abs=1e-12)
            corners = P[f"{side}_sole_corners"]
            np.testing.assert_allclose(corners.mean(axis=0), P[f"{side}_sole"], atol=1e-12)
            assert np.linalg.norm(corners[3] - corners[0]) == pytest.approx(robot.feet[side].length, abs=1e-12)


def test_missing_joint_angle_is_an_error(robot):
    q = dict(zip(robot.joint_names, np.zeros(robot.n_joints)))
    del q["left_knee_pitch"]
    with pytest.raises(ReproError, match="left_knee_pitch"):
        set_configuration(robot, [0, 0, 1, 1, 0, 0, 0], q)


# --- figures -----------------------------------------------------------------------------------

def test_every_registered_figure_names_a_shipped_config():
    for name in FIGURES:
        assert (REPO / "configs" / f"{name}.yaml").is_file(), name


def test_squat_figures_are_written_as_pngs_of_paper_size(run_dir, tmp_path):
    written = FIGURES["squat"](run_dir, tmp_path)
    names = sorted(p.name for p in written)
    assert names == ["fig6_squat_frames.png", "fig7_squat.png"]
    w7, h7 = png_size(tmp_path / "fig7_squat.png")
    assert 900 <= w7 <= 1400 and h7 > w7  # one column (3.5 in at 300 dpi plus legends), taller than wide
    w6, h6 = png_size(tmp_path / "fig6_squat_frames.png")
    assert 1900 <= w6 <= 2400 and h6 < w6 / 2  # full page width, a strip of frames
    assert not list(tmp_path.glob(".*.tmp"))  # no temporary file left behind


def test_figures_are_not_blank(run_dir, tmp_path):
    import matplotlib.image as mpimg

    for path in fig6_squat_frames(run_dir, tmp_path) + fig7_squat(run_dir, tmp_path):
        img = mpimg.imread(path)[..., :3]
        dark = (img.mean(axis=2) < 0.3).mean()
        assert 0.005 < dark < 0.3, f"{path.name}: {dark:.3%} dark pixels"
        red = ((img[..., 0] > 0.7) & (img[..., 1] < 0.4) & (img[..., 2] < 0.4)).mean()
        assert red > 1e-4, f"{path.name}: no red (desired values / CoM markers)"


def test_fig7_time_axis_ends_with_a_short_run(run_dir, tmp_path, monkeypatch):
    import repro.plots.common as common

    seen = []
    real = common.save_png  # fig7 is saved by common.finish_time_series
    monkeypatch.setattr(common, "save_png", lambda fig, path: (seen.append(fig.axes[0].get_xlim()), real(fig, path))[1])
    fig7_squat(run_dir, tmp_path)  # a 0.5 s run: Fig. 6's 1-3 s window must not stretch the axis to 3 s
    (x0, x1), = seen
    assert x0 == pytest.approx(0.0) and x1 == pytest.approx(0.5)


def test_figures_are_deterministic(run_dir, tmp_path):
    a = fig7_squat(run_dir, tmp_path / "a")[0].read_bytes()
    b = fig7_squat(run_dir, tmp_path / "b")[0].read_bytes()
    assert a == b


def test_a_run_without_meta_is_a_one_line_error(run_dir, tmp_path):
    (tmp_path / "trace.csv").write_bytes((run_dir / "trace.csv").read_bytes())
    with pytest.raises(ReproError, match="meta.json"):
        fig7_squat(tmp_path, tmp_path / "out")


def test_cli_plot_writes_the_figures(run_dir, tmp_path):
    from typer.testing import CliRunner

    from repro.cli import app

    res = CliRunner().invoke(app, ["plot", "squat", "--run", str(run_dir), "--out", str(tmp_path)])
    assert res.exit_code == 0, res.output
    assert (tmp_path / "fig6_squat_frames.png").is_file() and (tmp_path / "fig7_squat.png").is_file()

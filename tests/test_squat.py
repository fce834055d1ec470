"""The balanced squat end to end on a short horizon, and determinism of a run."""
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from repro.config import load_config
from repro.run import run_config
from repro.traces import read_meta

SQUAT = Path(__file__).resolve().parent.parent / "configs" / "squat.yaml"
MASS = 75.0  # kg
G = 9.81  # m/s^2


@pytest.fixture(scope="module")
def squat_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("squat")
    res = run_config(load_config(SQUAT, ["duration=2.0"]), out)
    return res, pd.read_csv(out / "trace.csv"), read_meta(out / "meta.json")


def test_two_second_squat_stays_up_on_both_feet(squat_run):
    res, d, meta = squat_run
    assert res.status == "ok" and meta["status"] == "ok" and meta["t_end"] == pytest.approx(2.0)
    assert d.lfoot_contact.iloc[1:].all() and d.rfoot_contact.iloc[1:].all()


def test_com_height_follows_its_reference(squat_run):
    _, d, _ = squat_run
    e = d[d.t >= 0.5]
    assert np.corrcoef(e.com_z, e.com_z_des)[0, 1] > 0.9
    # m: measured 18.6 mm (RMS 11.0 mm) of the 50 mm amplitude on this 2 s run, bound with 18 % margin;
    # a height loop off or of the wrong sign misses by the amplitude or more (tests/test_terms.py)
    assert (e.com_z - e.com_z_des).abs().max() < 0.022


def test_standing_weight_is_carried_by_the_ground(squat_run):
    """The mean vertical reaction over the run is m g within 1 % (the CoM ends where it started, on average)."""
    _, d, _ = squat_run
    assert d.grf_z.iloc[1:].mean() == pytest.approx(MASS * G, rel=0.01)


def test_newton_holds_on_the_trace(squat_run):
    """m dv = integral of (grf + push + m g) over 0.1 s windows, to 3 % of m g times the window."""
    _, d, meta = squat_run
    dt = meta["log_period"]
    w = int(round(0.1 / dt))
    v = d[["com_vx", "com_vy", "com_vz"]].to_numpy()
    F = d[["grf_x", "grf_y", "grf_z"]].to_numpy() + d[["push_x", "push_y", "push_z"]].to_numpy()
    F[:, 2] -= MASS * G
    for i in range(0, len(d) - w, w):
        impulse = F[i + 1:i + w + 1].sum(axis=0) * dt
        assert np.abs(MASS * (v[i + w] - v[i]) - impulse).max() < 0.03 * MASS * G * 0.1


def test_same_config_twice_gives_identical_traces(tmp_path):
    cfg = load_config(SQUAT, ["duration=0.3"])
    run_config(cfg, tmp_path / "a")
    run_config(cfg, tmp_path / "b")
    assert (tmp_path / "a" / "trace.csv").read_bytes() == (tmp_path / "b" / "trace.csv").read_bytes()


def test_meta_has_the_contract_fields(squat_run):
    _, _, meta = squat_run
    for key in ("status", "t_end", "total_mass", "fall_reason", "config", "config_sha256", "model",
                "control_period", "physics_step", "log_period", "versions", "git_commit", "wall_time_s"):
        assert key in meta
    assert meta["model"]["path"] == "repro/model/model_i.urdf"
    assert meta["total_mass"] == pytest.approx(MASS)


def test_a_fall_stops_the_run_writes_both_files_and_exits_1(tmp_path):
    """A 1 m/s initial shove is far beyond what the ZMP can recover inside the soles."""
    from typer.testing import CliRunner

    from repro.cli import app

    res = CliRunner().invoke(app, ["run", str(SQUAT), "--out", str(tmp_path), "--set", "duration=3",
                                   "--set", "initial.com_velocity=[1.0, 0, 0]"])
    assert res.exit_code == 1
    meta = read_meta(tmp_path / "meta.json")
    assert meta["status"] == "fell" and meta["fall_reason"]
    d = pd.read_csv(tmp_path / "trace.csv")
    assert d.t.iloc[-1] == pytest.approx(meta["t_end"]) and meta["t_end"] < 3.0


def test_reference_acceleration_is_the_derivative_of_the_reference_velocity():
    """The squat's com_acceleration (used by controller.com.feedforward) against a central difference of com_velocity."""
    from repro.model.robot import load_robot
    from repro.scenarios.squat import Squat

    cfg = load_config(SQUAT)
    robot = load_robot(cfg.model)
    sc = Squat(cfg, robot)
    sc.start()
    h = 1e-5
    for t in (0.1, 0.5, 0.99, 1.5, 3.7):  # inside and after the 1 s fade-in
        a = sc.references(t).com_acceleration[2]
        fd = (sc.references(t + h).com_velocity[2] - sc.references(t - h).com_velocity[2]) / (2 * h)
        assert a == pytest.approx(fd, rel=1e-5, abs=1e-6)


def test_feedforward_departure_tracks_the_height_better_and_is_off_by_default(tmp_path):
    """controller.com.feedforward adds M z_des'' to eq. 23: a smaller height error than the paper's PD alone."""
    assert load_config(SQUAT).controller.com.feedforward is False
    err = {}
    for ff in (False, True):
        out = tmp_path / str(ff)
        run_config(load_config(SQUAT, ["duration=3.0", f"controller.com.feedforward={str(ff).lower()}"]), out)
        d = pd.read_csv(out / "trace.csv")
        after = d[d.t > 1.0]  # after the fade-in
        err[ff] = float(np.sqrt(((after.com_z - after.com_z_des) ** 2).mean()))
    # measured on the full 10 s squat: 11.3 mm -> 8.6 mm RMS; here on 3 s, at least 15 % less
    assert err[True] < 0.85 * err[False]

"""Each perturbation of ``perturb:`` (repro.sim.perturb, issue 24) does what it says, and is off by default.

Statistical checks use enough draws that the stated tolerance is > 5 standard errors of the estimate.
"""
from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest

from repro.config import load_config
from repro.errors import ConfigError
from repro.model.pose import stand
from repro.model.robot import N_BASE, load_robot
from repro.run import REPO_ROOT, run_config
from repro.sim.perturb import Perturbation, _exp, _log, needs_view

SQUAT = REPO_ROOT / "configs" / "squat.yaml"
PUSH = REPO_ROOT / "configs" / "stand_push.yaml"


def cfg_with(*sets, base=SQUAT):
    return load_config(base, list(sets))


def standing(cfg):
    robot = load_robot(cfg.model)
    pert = Perturbation(cfg, robot)
    stand(robot, cfg.initial.knee)
    return robot, pert


def test_every_perturbation_is_off_by_default():
    cfg = load_config(SQUAT)
    robot, pert = standing(cfg)
    assert not needs_view(cfg.perturb) and pert.view is None and not pert.shapes_torques
    tau = np.arange(robot.n_joints, dtype=float)
    assert pert.torques(tau) is tau  # the computed torque object itself: traces stay byte-identical


@pytest.mark.parametrize("field,where,std", [("noise_q", "q", 0.01), ("noise_dq", "dq", 0.05),
                                              ("noise_angular_velocity", "w", 0.05), ("noise_orientation", "R", 0.01)])
def test_sensor_noise_has_its_std_on_the_controllers_input(field, where, std):
    cfg = cfg_with(f"perturb.{field}={std}", "sim.loop=python")
    robot, pert = standing(cfg)
    q, dq = robot.positions(), robot.velocities()
    errs = []
    for _ in range(400):
        pert.sense()
        qv, dqv = pert.view.positions(), pert.view.velocities()
        assert np.array_equal(qv[3:6], q[3:6]) and np.array_equal(dqv[3:6], dq[3:6])  # base position read exactly
        errs.append({"q": qv[N_BASE:] - q[N_BASE:], "dq": dqv[N_BASE:] - dq[N_BASE:], "w": dqv[:3] - dq[:3],
                     "R": _log(_exp(q[:3]).T @ _exp(qv[:3]))}[where])
    e = np.concatenate(errs)
    assert abs(e.std() / std - 1) < 0.06 and abs(e.mean()) < 0.1 * std  # >= 1200 draws: std's s.e. < 2 %
    assert np.array_equal(robot.positions(), q)  # the simulated robot is untouched


def test_delay_shifts_the_applied_torque_by_whole_ticks():
    cfg = cfg_with("perturb.delay=0.003")  # 3 control periods of 1 ms
    robot, pert = standing(cfg)
    applied = [pert.torques(np.full(robot.n_joints, float(k)))[0] for k in range(10)]
    assert applied == [0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0]  # the first computed one until then


def test_delay_must_be_whole_control_periods():
    with pytest.raises(ConfigError, match="perturb.delay = 0.0015: must be a whole multiple"):
        cfg_with("perturb.delay=0.0015")


@pytest.mark.parametrize("loop", ["compiled", "python"])
def test_delay_in_the_trace_holds_the_first_torque(tmp_path, loop):
    """With a 5 ms delay the torques logged at t = 0 and 5 ms (log period 5 ms) are both the first computed."""
    rows = {}
    for d in (0.0, 0.005):
        res = run_config(cfg_with("duration=0.02", f"sim.loop={loop}", f"perturb.delay={d}"), tmp_path / f"{loop}{d}")
        tr = pd.read_csv(res.out / "trace.csv")
        rows[d] = tr.filter(like="tau_").to_numpy()
    assert np.array_equal(rows[0.005][0], rows[0.005][1]) and not np.array_equal(rows[0.0][0], rows[0.0][1])
    assert np.array_equal(rows[0.005][0], rows[0.0][0])


def urdf_efforts(cfg) -> dict:
    """The URDF effort of each actuated joint (N m), read by DART."""
    robot = load_robot(cfg.model)
    return {n: robot.skel.getDof(N_BASE + i).getForceUpperLimit() for i, n in enumerate(robot.joint_names)}


@pytest.mark.parametrize("loop", ["compiled", "python"])
def test_torque_clamp_is_never_exceeded_and_peaks_are_reported(tmp_path, loop):
    cfg = cfg_with("duration=0.3", f"sim.loop={loop}", "perturb.torque_limit_scale=0.03")
    res = run_config(cfg, tmp_path / "c")
    tau = pd.read_csv(res.out / "trace.csv").filter(like="tau_")
    limit = {n: 0.03 * e for n, e in urdf_efforts(cfg).items()}  # N m: 0.03 x each joint's URDF effort
    assert all(np.abs(tau[f"tau_{n}"]).max() <= v for n, v in limit.items())
    assert res.meta["torque_limit"] == pytest.approx(limit)
    assert any(res.meta["peak_torque"][n] == pytest.approx(v) for n, v in limit.items())  # the clamp binds somewhere
    assert set(res.meta["peak_torque"]) == {c[4:] for c in tau.columns}
    assert all(res.meta["peak_torque"][c[4:]] >= np.abs(tau[c]).max() - 1e-6 for c in tau.columns)  # meta rounds to 1e-6 N m


def test_sim_torque_limits_clamp_to_the_urdf_effort():
    """sim.torque_limits: true clamps every applied torque to its joint's URDF effort, in both directions; off, no clamp."""
    cfg = cfg_with("sim.torque_limits=true")
    robot, pert = standing(cfg)
    effort = np.array(list(urdf_efforts(cfg).values()))
    assert effort.min() >= 30.0 and effort.max() <= 300.0  # N m: realistic for 75 kg (build_urdf.EFFORT), not 1000
    assert np.array_equal(pert.torques(np.full(robot.n_joints, 1e4)), effort)
    assert np.array_equal(pert.torques(np.full(robot.n_joints, -1e4)), -effort)
    assert np.array_equal(pert.torques(0.5 * effort), 0.5 * effort)  # below the limit: untouched
    _, off = standing(cfg_with("sim.torque_limits=false"))
    assert off.torques(np.full(robot.n_joints, 1e4)).max() == 1e4


@pytest.mark.parametrize("loop", ["compiled", "python"])
def test_too_low_a_torque_limit_lets_the_squat_sag(tmp_path, loop):
    """The squat's knees need about 58 N m in its first 1.5 s: clamped to 0.15 x 300 N m = 45 N m the CoM sags far below
    its reference, while at the URDF effort (300 N m) the clamp never binds and the trace is the unlimited one."""
    err = {}
    for name, sets in (("free", []), ("limited", ["sim.torque_limits=true"]),
                       ("low", ["sim.torque_limits=true", "perturb.torque_limit_scale=0.15"])):
        res = run_config(cfg_with("duration=1.5", f"sim.loop={loop}", *sets), tmp_path / name)
        tr = pd.read_csv(res.out / "trace.csv")
        err[name] = float((tr.com_z - tr.com_z_des).min())  # m, the deepest sag below the reference
        if name == "low":
            assert np.abs(tr.filter(like="tau_").to_numpy()).max() <= 45.0
    assert err["limited"] == err["free"]
    assert err["free"] > -0.02 and err["low"] < -0.1  # m: the reference within 2 cm, sagging more than 10 cm


def test_payload_adds_its_mass_to_the_measured_weight(tmp_path):
    cfg = load_config(PUSH, ["duration=1.0", "scenario.push_force=0", "perturb.payload=10", "sim.loop=python"])
    res = run_config(cfg, tmp_path / "p")
    tr = pd.read_csv(res.out / "trace.csv")
    weight = tr.grf_z[tr.t > 0.7].mean()
    assert res.meta["total_mass"] == pytest.approx(85.0) and res.meta["controller_mass"] == pytest.approx(75.0)
    assert weight == pytest.approx(85.0 * 9.81, rel=0.01)  # standing still: GRF = m g to 1 %


def test_model_error_changes_the_controllers_model_only():
    cfg = cfg_with("perturb.mass_scale=1.1", "perturb.com_offset=[0.02,-0.01,0]", "sim.loop=python")
    robot, pert = standing(cfg)
    pert.sense()
    assert pert.view.mass == pytest.approx(1.1 * 75.0) and robot.mass == pytest.approx(75.0)
    assert np.allclose(pert.view.com() - robot.com(), [0.02, -0.01, 0.0], atol=1e-12)  # same masses' ratios: same CoM


def test_link_masses_are_scaled_per_seed():
    draws = []
    for seed in (0, 0, 1):
        _, pert = standing(cfg_with("perturb.link_mass_std=0.1", f"seed={seed}", "sim.loop=python"))
        draws.append(pert.mass_factors)
    assert np.array_equal(draws[0], draws[1]) and not np.array_equal(draws[0], draws[2])
    assert 0.02 < np.std(draws[0]) < 0.2 and np.all(np.abs(draws[0] - 1) <= 0.3 + 1e-12)


def test_the_compiled_loop_refuses_what_it_cannot_perturb():
    with pytest.raises(ConfigError, match=r"sim.loop = compiled does not support perturb.payload = 5.0"):
        cfg_with("perturb.payload=5")


def test_same_seed_same_trace_bytes(tmp_path):
    sets = ["duration=0.15", "sim.loop=python", "perturb.noise_q=0.005", "perturb.link_mass_std=0.05", "perturb.torque_noise=2"]
    out = [run_config(cfg_with(*sets, f"seed={s}"), tmp_path / f"{i}").out for i, s in enumerate((3, 3, 4))]
    a, b, c = ((o / "trace.csv").read_bytes() for o in out)
    assert a == b and a != c
    assert json.loads((out[0] / "meta.json").read_text())["config"]["seed"] == 3

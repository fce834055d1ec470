"""DART's constraint contact (sim.contact.model: dart): corner view, weight, falls, determinism."""
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from repro.config import load_config
from repro.control.controller import Controller, References
from repro.control.distribution import centre_of_pressure
from repro.model.pose import stand
from repro.model.robot import N_BASE, load_robot
from repro.run import run_config
from repro.sim.dart_contact import CONTACT_HOLD, FORCE_EPS, REST_PENETRATION, bilinear_weights, corner_view, hold_flags
from repro.sim.world import Simulation

CONFIGS = Path(__file__).resolve().parent.parent / "configs"
G = 9.81  # m/s^2


def test_bilinear_weights_reproduce_the_point():
    """sum w = 1 and sum w c = p on the unit square, w >= 0 inside: the CoP survives the aggregation."""
    corners = np.array([[0, 0], [0, 1], [1, 1], [1, 0]], dtype=float)  # heel-right, heel-left, toe-left, toe-right
    rng = np.random.default_rng(0)
    for u, v in rng.uniform(0, 1, (10, 2)):
        w = np.array(bilinear_weights(u, v))
        assert w.sum() == pytest.approx(1.0, abs=1e-15)
        assert w @ corners == pytest.approx([u, v], abs=1e-15)
        assert (w >= 0).all()


def _standing(model: str, seconds: float):
    """A robot standing still under the controller on DART's contact; returns (robot, sim, states)."""
    cfg = load_config(CONFIGS / "squat_full_body.yaml", [f"model={model}"])
    robot = load_robot(model)
    sim = Simulation(robot, cfg.sim)
    stand(robot, cfg.initial.knee, sink=REST_PENETRATION)
    controller = Controller(robot, cfg.controller)
    refs = References(com=robot.com(), com_velocity=np.zeros(3))
    states = []
    for _ in range(int(round(seconds / cfg.sim.physics_step))):
        sim.tau = controller.compute(refs).tau
        states.append(sim.step())
    return robot, sim, states


@pytest.fixture(scope="module")
def standing_ii():
    return _standing("model_ii", 0.5)


def test_contact_carries_the_weight(standing_ii):
    """Standing still, the corner forces of the ground on the robot sum to (0, 0, m g) within 0.5 %."""
    robot, sim, states = standing_ii
    F = np.mean([s.forces.sum(axis=0) for s in states[-100:]], axis=0)  # N, last 0.1 s
    assert F[2] == pytest.approx(robot.mass * G, rel=5e-3)
    assert np.hypot(F[0], F[1]) < 5e-3 * robot.mass * G
    last = states[-1]
    assert last.active.reshape(2, 4).any(axis=1).all()  # both soles in contact
    assert (last.forces[:, 2] >= 0).all()  # unilateral: no corner pulls


def test_corner_view_keeps_each_foots_force_and_cop(standing_ii):
    """The per-corner state has DART's total force per foot and its centre of pressure."""
    robot, sim, states = standing_ii
    result = sim.world.getLastCollisionResult()
    state = states[-1]
    assert result.getNumContacts() >= 4
    for k, side in enumerate(("left", "right")):
        forces, points = [], []
        for i in range(result.getNumContacts()):
            c = result.getContact(i)
            names = {c.collisionObject1.getShapeFrame().getBodyNodePtr().getName(),
                     c.collisionObject2.getShapeFrame().getBodyNodePtr().getName()}
            if f"{side}_foot" in names:
                forces.append(-np.asarray(c.force) if "ground" in c.collisionObject1.getShapeFrame().getBodyNodePtr().getName()
                              else np.asarray(c.force))
                points.append(np.asarray(c.point))
        forces, points = np.array(forces), np.array(points)
        corner_f = state.forces[4 * k:4 * k + 4]
        assert corner_f.sum(axis=0) == pytest.approx(forces.sum(axis=0), abs=1e-9)
        cop_dart = centre_of_pressure(forces, points)
        cop_corners = centre_of_pressure(corner_f, state.points[4 * k:4 * k + 4])
        assert cop_corners == pytest.approx(cop_dart, abs=1e-6)  # m; the sole sits ~10 um in the ground


def test_only_the_soles_touch_when_standing(standing_ii):
    robot, sim, states = standing_ii
    assert sim.fall_reason() is None and sim.contact.foreign_contacts == []


def test_a_hand_on_the_ground_is_a_fall():
    """A robot lowered until its hanging hands are 1 cm in the ground: the hands' contacts are a fall."""
    cfg = load_config(CONFIGS / "squat_full_body.yaml")
    robot = load_robot("model_ii")
    sim = Simulation(robot, cfg.sim)
    stand(robot, cfg.initial.knee, sink=REST_PENETRATION)
    hand = robot.skel.getBodyNode("left_hand")
    tip = robot.points_world(hand, np.array([[0.0, 0.0, -0.15]]))[0]  # bottom of the hand box, m
    q = robot.skel.getPositions()
    q[N_BASE - 1] -= tip[2] + 0.01  # m, FreeJoint z: the whole robot lowered
    robot.skel.setPositions(q)
    sim.contact.evaluate()  # before the first step: the contacts of the current geometry
    reason = sim.fall_reason()
    assert reason is not None and "left_hand" in reason and "right_hand" in reason


def test_squat_full_body_one_second_is_ok_and_moves_the_arms(tmp_path):
    cfg = load_config(CONFIGS / "squat_full_body.yaml", ["duration=1.0"])
    res = run_config(cfg, tmp_path)
    assert res.status == "ok", res.fall_reason
    d = pd.read_csv(tmp_path / "trace.csv")
    arm = [c for c in d.columns if c.startswith("q_left_shoulder_")]
    assert len(arm) == 3
    assert (d.lfoot_contact > 0.5).all() and (d.rfoot_contact > 0.5).all()
    assert (d[[c for c in d.columns if c.startswith("tau_") and "shoulder_pitch" in c]].abs().max() > 0.1).all()


def test_dart_contact_run_is_deterministic(tmp_path):
    cfg = load_config(CONFIGS / "squat_full_body.yaml", ["duration=0.5"])
    run_config(cfg, tmp_path / "a")
    run_config(cfg, tmp_path / "b")
    assert (tmp_path / "a" / "trace.csv").read_bytes() == (tmp_path / "b" / "trace.csv").read_bytes()


def _numpy_corner_view(raw, T, corners_local, sizes):
    """The per-corner view as numpy computes it (the form ``corner_view`` replaced): the products' bits are numpy's."""
    nf = len(T)
    F, Fp, touch = np.zeros((nf, 3)), np.zeros((nf, 2)), [[] for _ in range(nf)]
    for k, sign, fx, fy, fz, px, py, pz in raw:
        k = int(k)
        f = (-np.array([fx, fy, fz])).tolist() if sign < 0 else [fx, fy, fz]
        F[k] += f
        Fp[k] += (f[2] * px, f[2] * py)
        touch[k].append(np.array([px, py, pz]))
    corners = corners_local @ T[:, :3, :3].transpose(0, 2, 1) + T[:, None, :3, 3]
    forces, active = np.zeros((nf, 4, 3)), np.zeros((nf, 4), dtype=bool)
    for k in range(nf):
        if not touch[k]:
            continue
        if F[k, 2] > FORCE_EPS:
            cop = Fp[k] / F[k, 2]
            local = T[k, :3, :3].T @ (np.array([cop[0], cop[1], 0.0]) - T[k, :3, 3])
            u = min(max(float((local[0] - corners_local[k, 0, 0]) / sizes[k, 0]), 0.0), 1.0)
            v = min(max(float((local[1] - corners_local[k, 0, 1]) / sizes[k, 1]), 0.0), 1.0)
            for j, w in enumerate(bilinear_weights(u, v)):
                forces[k, j] = (w * F[k, 0], w * F[k, 1], w * F[k, 2])
                active[k, j] = w > 0.0
        else:
            for p in touch[k]:
                active[k, int(np.argmin(np.linalg.norm(corners[k] - p, axis=1)))] = True
    return corners.reshape(-1, 3), forces.reshape(-1, 3), active.reshape(-1)


def test_corner_view_gives_numpys_bits():
    """The compiled per-corner view equals numpy's form of it bit for bit on 3000 random steps: DART-like transforms
    (column-major, rotated soles), 0-6 contacts per foot on either side of DART's pair, loaded, unloaded (touching
    without force: the nearest corners) and untouched feet, centres of pressure inside and outside the sole."""
    rng = np.random.default_rng(7)
    corners_local = np.array([[[-0.08, -0.05, -0.05], [-0.08, 0.05, -0.05], [0.14, 0.05, -0.05], [0.14, -0.05, -0.05]]] * 2)
    sizes = np.array([[0.22, 0.10]] * 2)
    points, forces, active = np.empty((8, 3)), np.empty((8, 3)), np.empty(8, dtype=np.bool_)
    for _ in range(3000):
        T = []
        for _ in range(2):
            Q, _r = np.linalg.qr(rng.normal(size=(3, 3)))
            M = np.eye(4)
            M[:3, :3], M[:3, 3] = Q, rng.normal(size=3) * [1.0, 0.3, 0.05]
            T.append(np.asfortranarray(M))
        T = np.array(T)
        raw = []
        for k in range(2):
            load = rng.choice([0.0, 1e-12, 1.0])
            for _ in range(rng.integers(0, 7)):
                f = rng.normal(size=3) * [50, 50, 200] + [0, 0, 300]
                raw.append((k, rng.choice([-1.0, 1.0]), *(f * load), *(T[k, :3, 3] + rng.normal(size=3) * [0.15, 0.08, 0.01])))
        raw = np.array(raw, dtype=np.float64).reshape(-1, 8)
        corner_view(raw, T, corners_local, sizes, points, forces, active)
        P, Fc, A = _numpy_corner_view(raw, T, corners_local, sizes)
        assert np.array_equal(points, P) and np.array_equal(forces, Fc) and np.array_equal(active, A)


def test_contact_hold_keeps_a_feet_flags_for_two_ms_only():
    """CONTACT_HOLD: a foot that loses its contacts keeps its last flags up to 2 ms, then has none; a touching foot
    records its own."""
    last_touch, last_mask = np.full(2, -np.inf), np.zeros((2, 4), dtype=bool)
    flags = np.array([True, True, False, False, False, False, True, True])
    assert hold_flags(flags.copy(), 0.010, last_touch, last_mask, CONTACT_HOLD) == 0
    for t, kept in ((0.011, True), (0.012, True), (0.0121, False)):
        lost = np.zeros(8, dtype=bool)
        assert hold_flags(lost, t, last_touch, last_mask, CONTACT_HOLD) == (2 if kept else 0)
        assert np.array_equal(lost, flags if kept else np.zeros(8, dtype=bool))

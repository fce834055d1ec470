"""The contact force QP (repro.control.qp): constraints hold, the paper's forces are kept when they
are feasible, the GAF, CoP and yaw moment are kept when they can be, the fallbacks are the stated
ones, and in closed loop the QP never commands a pulling corner."""
from pathlib import Path

import numpy as np
import pytest

from repro.config import ControllerCfg, QpCfg, load_config
from repro.control.distribution import centre_of_pressure, distribute_contact_forces
from repro.control.qp import (QpWorkspace, _cop_reachable, commanded_force_checks, distribute, project_contact_forces,
                              wrench_rows)
from repro.control import qp as qp_module
from repro.control.controller import Controller
from repro.control.support import convex_hull, inside_polygon, project_to_polygon
from repro.control.yaw import yaw_contact_forces
from repro.model.robot import load_robot

CONFIGS = Path(__file__).resolve().parent.parent / "configs"
# both soles of model I, feet 0.18 m apart (m): heel at x = -0.05, toe at x = +0.10
FEET = np.array([[-0.05, 0.04, 0], [-0.05, 0.14, 0], [0.10, 0.14, 0], [0.10, 0.04, 0],
                 [-0.05, -0.14, 0], [-0.05, -0.04, 0], [0.10, -0.04, 0], [0.10, -0.14, 0]], dtype=float)
CFG = QpCfg(mu=0.8, cone_faces=8, fz_min=5.0)
MU_IN = CFG.mu * np.cos(np.pi / CFG.cone_faces)  # the inscribed pyramid's face distance / n
FORCE_TOL = 1e-6  # N: daqp's default primal tolerance is 1e-6 on the scaled rows; forces are ~100 N
COP_SOFT_TOL = 1e-5  # m: residual of the soft CoP rows at w_moment = 1e6 / m^2 (measured ~3e-6 m)


def _random_case(r, zmp_scale=1.0, horizontal=60.0):
    f_P = np.array([r.normal(0, horizontal), r.normal(0, horizontal), -r.uniform(300, 900)])
    zmp = np.array([0.025, 0.0]) + zmp_scale * np.array([r.uniform(-0.075, 0.075), r.uniform(-0.14, 0.14)])
    return f_P, zmp


def _yaw(f, points):
    p = points[:, :2] - points[:, :2].mean(axis=0)
    return float(np.sum(p[:, 0] * f[:, 1] - p[:, 1] * f[:, 0]))


def _assert_feasible(f, cfg=CFG):
    n = -f[:, 2]
    assert n.min() >= cfg.fz_min - FORCE_TOL
    th = 2 * np.pi * np.arange(cfg.cone_faces) / cfg.cone_faces
    faces = f[:, :2] @ np.vstack([np.cos(th), np.sin(th)])  # alpha x K
    assert (faces - cfg.mu * np.cos(np.pi / cfg.cone_faces) * n[:, None]).max() <= FORCE_TOL


@pytest.mark.parametrize("seed", range(10))
def test_forces_satisfy_unilateral_and_friction_constraints(seed):
    """Any GAF and ZMP, even outside the support or the cone: every point pushes, inside the pyramid."""
    r = np.random.default_rng(seed)
    f_P, zmp = _random_case(r, zmp_scale=2.0, horizontal=400.0)
    res = project_contact_forces(distribute_contact_forces(f_P, zmp, FEET), FEET, CFG)
    assert res.level <= 3  # the solver answered (level 4 is the clipped fallback)
    _assert_feasible(res.f_S)


@pytest.mark.parametrize("seed", range(10))
def test_feasible_paper_forces_are_returned_unchanged_by_the_solver(seed):
    """Where eqs. 10-11 already push and lie in the cone, the QP's optimum is the paper's forces."""
    r = np.random.default_rng(100 + seed)
    f_P, zmp = _random_case(r, zmp_scale=0.3, horizontal=60.0)
    f_ref = distribute_contact_forces(f_P, zmp, FEET)
    assert -f_ref[:, 2].max() >= CFG.fz_min  # the case is one where the paper's forces are feasible
    res = project_contact_forces(f_ref, FEET, CFG, shortcut=False)
    assert res.level == 0 and res.iterations >= 1  # solved, not short-cut
    np.testing.assert_allclose(res.f_S, f_ref, atol=FORCE_TOL)


@pytest.mark.parametrize("seed", range(10))
def test_pulling_paper_forces_are_replaced_keeping_gaf_cop_and_yaw(seed):
    """A ZMP over one sole: eq. 10 pulls at the other sole; the QP pushes everywhere and keeps the wrench."""
    r = np.random.default_rng(200 + seed)
    f_P = np.array([r.normal(0, 40), r.normal(0, 40), -r.uniform(400, 900)])
    zmp = np.array([r.uniform(-0.03, 0.09), r.choice([-1, 1]) * r.uniform(0.10, 0.13)])  # inside one sole
    f_ref = distribute_contact_forces(f_P, zmp, FEET)
    assert f_ref[:, 2].max() > 0  # the paper's forces pull somewhere
    res = project_contact_forces(f_ref, FEET, CFG)
    assert res.level == 0
    _assert_feasible(res.f_S)
    np.testing.assert_allclose(res.f_S.sum(axis=0), f_P, atol=FORCE_TOL)
    np.testing.assert_allclose(centre_of_pressure(res.f_S, FEET), zmp, atol=1e-9)
    assert _yaw(res.f_S, FEET) == pytest.approx(_yaw(f_ref, FEET), abs=1e-6)


def test_normal_forces_are_the_minimum_norm_ones_among_feasible_forces():
    """Eq. 10's criterion under the constraints: no feasible change keeping the wrench lowers ||f_z||."""
    f_P, zmp = np.array([20.0, -10.0, -700.0]), np.array([0.085, 0.05])
    f_ref = distribute_contact_forces(f_P, zmp, FEET)
    res = project_contact_forces(f_ref, FEET, CFG)
    assert f_ref[:, 2].max() > 0 and res.level == 0  # constrained: the paper's forces pull
    E = wrench_rows(FEET[:, :2] - FEET[:, :2].mean(axis=0))
    null = np.linalg.svd(E)[2][6:]  # directions keeping GAF, CoP and yaw
    r = np.random.default_rng(3)
    tried = 0
    for _ in range(2000):
        d = (r.normal(size=len(null)) @ null).reshape(-1, 3)
        for step in (1e-3, 1e-1, 10.0):  # N
            f = res.f_S + step * d / np.abs(d).max()
            if -f[:, 2].min() < CFG.fz_min:
                continue
            try:
                _assert_feasible(f)
            except AssertionError:
                continue
            tried += 1
            assert np.linalg.norm(f[:, 2]) >= np.linalg.norm(res.f_S[:, 2]) - 1e-9
    assert tried > 100


def test_zmp_outside_the_reachable_set_drops_the_cop_rows_and_keeps_the_gaf():
    """Fallback level 1: the GAF is kept exactly, the CoP goes to the nearest reachable point."""
    f_P, zmp = np.array([30.0, 20.0, -700.0]), np.array([0.3, 0.05])
    res = project_contact_forces(distribute_contact_forces(f_P, zmp, FEET), FEET, CFG)
    assert res.level == 1
    _assert_feasible(res.f_S)
    np.testing.assert_allclose(res.f_S.sum(axis=0), f_P, atol=FORCE_TOL)
    # reachable CoPs with n_j >= fz_min: (alpha fz_min c + (N - alpha fz_min) hull) / N, c the centroid
    N, a, c = -f_P[2], len(FEET) * CFG.fz_min, FEET[:, :2].mean(axis=0)
    q = project_to_polygon((N * zmp - a * c) / (N - a), convex_hull(FEET))
    np.testing.assert_allclose(centre_of_pressure(res.f_S, FEET), (a * c + (N - a) * q) / N, atol=COP_SOFT_TOL)


def test_gaf_outside_the_friction_cone_keeps_the_vertical_and_saturates_the_horizontal():
    """Fallback level 2: |f_x| > mu' N cannot be produced; the vertical GAF holds, f_x hits the pyramid."""
    f_P = np.array([600.0, 0.0, -735.0])  # along a face normal of the 8-face pyramid
    res = project_contact_forces(distribute_contact_forces(f_P, np.array([0.02, 0.0]), FEET), FEET, CFG)
    assert res.level == 2
    _assert_feasible(res.f_S)
    total = res.f_S.sum(axis=0)
    assert total[2] == pytest.approx(f_P[2], abs=FORCE_TOL)
    assert total[0] == pytest.approx(MU_IN * 735.0, rel=1e-6)


def test_yaw_moment_of_the_yaw_layer_is_kept():
    """With eq. 21's couple added to the paper's forces, the QP keeps that yaw moment."""
    f_P, zmp = np.array([10.0, 0.0, -700.0]), np.array([0.088, -0.02])
    f_ref = distribute_contact_forces(f_P, zmp, FEET) + yaw_contact_forces(15.0, FEET)  # 15 N m on the robot
    res = project_contact_forces(f_ref, FEET, CFG)
    assert res.level == 0 and f_ref[:, 2].max() > 0
    assert _yaw(res.f_S, FEET) == pytest.approx(-15.0 + _yaw(distribute_contact_forces(f_P, zmp, FEET), FEET), abs=1e-6)


def test_single_foot_cop_and_gaf():
    """Four points (one sole): the same properties hold with alpha = 4."""
    sole = FEET[:4]
    f_P, zmp = np.array([15.0, -25.0, -735.0]), np.array([0.095, 0.10])
    res = project_contact_forces(distribute_contact_forces(f_P, zmp, sole), sole, CFG)
    assert res.level == 0
    _assert_feasible(res.f_S)
    np.testing.assert_allclose(res.f_S.sum(axis=0), f_P, atol=FORCE_TOL)
    np.testing.assert_allclose(centre_of_pressure(res.f_S, sole), zmp, atol=1e-9)


@pytest.mark.parametrize("seed", range(10))
def test_cop_reachability_matches_the_convex_hull(seed):
    r = np.random.default_rng(300 + seed)
    p = r.uniform(-0.2, 0.2, size=(8, 2))
    hull = convex_hull(p)
    for q in r.uniform(-0.25, 0.25, size=(50, 2)):
        assert _cop_reachable(p, q) == inside_polygon(q, hull)


def test_solve_time_is_a_fraction_of_the_control_period():
    """Median over 200 pulling cases: wall time of the whole QP step and daqp's own < 0.2 ms (20 % of 1 ms).

    Each case is solved five times and its cost is the fastest of the five, the estimator of `repro bench`
    (docs/qp.md): a single wall-clock sample also measures this shared machine's load and the first call's cold
    caches (one sample per case: medians of 148-153 us, and one failure in a full suite run; the fastest of
    three: 88 us, daqp's own 42 us; in a slow spell of the machine, DART's step at 42 us instead of 17, the
    fastest of three gave 155-161 us in the trees before and after session 10 alike, and 265 us once in a full
    suite: five samples, the same bound).
    """
    r = np.random.default_rng(11)
    wall, solver = [], []
    for _ in range(200):
        f_P, zmp = _random_case(r, zmp_scale=1.5, horizontal=200.0)
        f_ref = distribute_contact_forces(f_P, zmp, FEET)
        runs = [project_contact_forces(f_ref, FEET, CFG, shortcut=False) for _ in range(5)]
        wall.append(min(res.wall_s for res in runs))
        solver.append(min(res.solver_s for res in runs))
    assert np.median(solver) < 2e-4 and np.median(wall) < 2e-4


def test_warm_started_workspace_gives_the_cold_answer_in_fewer_iterations():
    """A slowly moving ZMP that leaves the support (levels 0 and 1): the run's warm-started daqp models
    give the forces of a cold solve of each problem, and take fewer iterations in all."""
    ws = QpWorkspace()
    warm_its = cold_its = 0
    levels = set()
    for t in np.linspace(0.0, 1.0, 200):
        f_P = np.array([80.0 * np.sin(6 * t), 40.0 * np.cos(5 * t), -600.0])
        zmp = np.array([0.025 + 0.12 * np.sin(4 * t), 0.2 * np.sin(3 * t)])  # beyond the soles at the extremes
        f_ref = distribute_contact_forces(f_P, zmp, FEET)
        cold = project_contact_forces(f_ref, FEET, CFG, shortcut=False)
        warm = project_contact_forces(f_ref, FEET, CFG, shortcut=False, workspace=ws)
        assert warm.level == cold.level and warm.exitflag == 1
        np.testing.assert_allclose(warm.f_S, cold.f_S, atol=FORCE_TOL)
        warm_its += warm.iterations
        cold_its += cold.iterations
        levels.add(warm.level)
    assert levels == {0, 1}
    assert warm_its < 0.6 * cold_its


def test_prepared_workspace_sets_up_every_model_before_the_run_and_gives_the_cold_answer():
    """``QpWorkspace.prepare`` sets up the four models (levels 0-3) of each point count, so no tick pays daqp's
    setup; solving from a prepared workspace then creates no model and gives a cold solve's forces."""
    ws = QpWorkspace()
    ws.prepare((4, 8), CFG)
    sets = dict(ws._sets)
    assert set(sets) == {4, 8}
    assert all(md.ctl.shape[0] == len(qp_module.HARD_ROWS_BY_LEVEL) and (md.ctl[:, :3] != 0).all() for md in sets.values())
    assert all((md.ctl[:, 3] == 0).all() for md in sets.values())  # marked cold after the warm-up calls
    levels = set()
    for t in np.linspace(0.0, 1.0, 60):
        f_P = np.array([80.0 * np.sin(6 * t), 40.0 * np.cos(5 * t), -600.0])
        zmp = np.array([0.025 + 0.12 * np.sin(4 * t), 0.2 * np.sin(3 * t)])
        f_ref = distribute_contact_forces(f_P, zmp, FEET)
        cold = project_contact_forces(f_ref, FEET, CFG, shortcut=False)
        warm = project_contact_forces(f_ref, FEET, CFG, shortcut=False, workspace=ws)
        assert warm.level == cold.level and warm.exitflag == 1
        np.testing.assert_allclose(warm.f_S, cold.f_S, atol=FORCE_TOL)
        levels.add(warm.level)
    assert levels == {0, 1} and ws._sets == sets


def test_tick_wrench_rows_are_those_of_the_points_about_their_centroid_bit_for_bit():
    """The step writes the wrench rows about the points' centroid into the workspace; they are the same bits as
    ``wrench_rows`` of the points minus their numpy centroid, on random yawed soles."""
    r = np.random.default_rng(17)
    ws = QpWorkspace()
    for _ in range(50):
        yaw = r.uniform(-np.pi, np.pi)
        R = np.array([[np.cos(yaw), -np.sin(yaw)], [np.sin(yaw), np.cos(yaw)]])
        pts = FEET.copy()
        pts[:, :2] = FEET[:, :2] @ R.T + r.uniform(-1, 1, size=2)
        f_ref = distribute_contact_forces(np.array([30.0, -20.0, -650.0]), pts[:, :2].mean(axis=0) + [0.0, 0.13], pts)
        project_contact_forces(f_ref, pts, CFG, shortcut=False, workspace=ws)
        xy = pts[:, :2]
        expected = wrench_rows(xy - xy.sum(axis=0) / len(xy))
        md = ws.models(len(pts), CFG)
        o_E = 5 + 2 * CFG.cone_faces
        assert np.array_equal(md.sh[o_E:o_E + expected.size].reshape(expected.shape), expected)
        assert _cop_reachable(xy - xy.mean(axis=0), np.zeros(2))


def test_workspace_serves_a_new_qp_config_with_that_configs_answer():
    """A workspace used with a second QpCfg rebuilds its tables and models: each answer is its config's cold one."""
    other = QpCfg(mu=0.4, cone_faces=6, fz_min=20.0)
    ws = QpWorkspace()
    f_ref = distribute_contact_forces(np.array([120.0, 0.0, -600.0]), np.array([0.02, 0.12]), FEET)
    for cfg in (CFG, other, CFG):
        warm = project_contact_forces(f_ref, FEET, cfg, workspace=ws)
        cold = project_contact_forces(f_ref, FEET, cfg)
        assert warm.level == cold.level
        np.testing.assert_allclose(warm.f_S, cold.f_S, atol=FORCE_TOL)
        _assert_feasible(warm.f_S, cfg)
    assert not np.allclose(project_contact_forces(f_ref, FEET, other).f_S, project_contact_forces(f_ref, FEET, CFG).f_S)


@pytest.mark.parametrize("cfg", [CFG, QpCfg(), QpCfg(mu=0.3, cone_faces=4, fz_min=50.0)])
def test_warm_up_problems_run_every_level(cfg):
    """``QpWorkspace.prepare`` runs the tick on one problem per level: each starts at its level and is solved."""
    for alpha in (4, 8):
        res = [project_contact_forces(f, p, cfg, shortcut=False) for f, p in qp_module._warm_up_problems(alpha, cfg)]
        assert [r.level for r in res] == [0, 1, 2, 3]
        assert all(r.exitflag == 1 for r in res)


def test_qp_controller_prepares_its_workspace():
    robot = load_robot("model_i")
    ctrl = Controller(robot, ControllerCfg(distribution="qp"))
    assert set(ctrl.qp_workspace._sets) == {4, 8}
    assert not Controller(robot, ControllerCfg(distribution="pinv")).qp_workspace._sets


def test_pinv_dispatch_is_the_identity_and_counts_pulls():
    f = distribute_contact_forces(np.array([0.0, 0.0, -700.0]), np.array([0.02, 0.12]), FEET)  # over the left sole
    out, qp = distribute(ControllerCfg(distribution="pinv"), f, FEET)
    assert out is f and qp is None
    pull, outside = commanded_force_checks(out, mu=1.0)
    assert pull == int((f[:, 2] > 0).sum()) and pull > 0 and outside == 0
    out, qp = distribute(ControllerCfg(distribution="qp"), f, FEET)
    assert qp is not None and commanded_force_checks(out, mu=1.0) == (0, 0)


def test_outside_cone_count():
    f = np.array([[0.9, 0.0, -1.0], [0.0, 1.1, -1.0], [0.0, 0.0, 1.0]])  # inside, outside, pulling
    assert commanded_force_checks(f, mu=1.0) == (1, 1)


def _lateral_push_config(distribution: str):
    """2 s standing with a 150 N push to the left at 1.0-1.1 s, every tick logged."""
    return load_config(CONFIGS / "stand_push.yaml", ["duration=2.0", f"controller.distribution={distribution}",
                                                     "scenario.push_force=150", "scenario.push_direction=90",
                                                     "sim.log_period=0.001"])


@pytest.fixture(scope="module")
def lateral_push(tmp_path_factory):
    from repro.run import run_config
    from repro.traces import read_trace

    out = {}
    for d in ("pinv", "qp"):
        path = tmp_path_factory.mktemp(d)
        res = run_config(_lateral_push_config(d), path)
        out[d] = (res, read_trace(path / "trace.csv"), path)
    return out


def test_qp_never_commands_pulling_where_the_pseudo_inverse_does(lateral_push):
    (res_p, pinv, _), (res_q, qp, _) = lateral_push["pinv"], lateral_push["qp"]
    assert res_p.status == "ok" and res_q.status == "ok"
    assert (pinv.pull_corners > 0).any()  # the push makes eq. 10 pull
    assert (qp.pull_corners == 0).all() and (qp.cone_violations == 0).all()
    assert (qp.qp_fallback == 0).any() and qp.qp_fallback.notna().all() and pinv.qp_fallback.isna().all()
    assert qp.qp_wall_us.isna().all()  # timing is off by default: traces stay reproducible


def test_same_qp_config_twice_gives_identical_traces(lateral_push, tmp_path):
    from repro.run import run_config

    run_config(_lateral_push_config("qp"), tmp_path)
    assert (tmp_path / "trace.csv").read_bytes() == (lateral_push["qp"][2] / "trace.csv").read_bytes()


def test_squat_with_qp_is_the_squat_with_pinv_while_pinv_pushes(tmp_path):
    """The squat's pseudo-inverse forces never pull: the QP returns them, the traces are the same bytes."""
    from repro.run import run_config

    a, b = tmp_path / "pinv", tmp_path / "qp"
    run_config(load_config(CONFIGS / "squat.yaml", ["duration=1.0", "sim.loop=python"]), a)
    run_config(load_config(CONFIGS / "squat.yaml", ["duration=1.0", "sim.loop=python", "controller.distribution=qp"]), b)
    import pandas as pd
    ta, tb = pd.read_csv(a / "trace.csv"), pd.read_csv(b / "trace.csv")
    assert (ta.pull_corners == 0).all()
    cols = [c for c in ta.columns if c != "qp_fallback"]
    assert ta[cols].equals(tb[cols]) and (tb.qp_fallback == 0).all()


def test_cpu_clock_is_read_only_when_the_timing_is_logged(monkeypatch):
    """Without controller.qp.log_timing the QP step does not read the thread's CPU clock (a system call,
    5 us on the project machine) and reports cpu_s as NaN; with it, cpu_s is that clock's difference."""
    reads = []
    monkeypatch.setattr(qp_module.time, "thread_time", lambda: reads.append(1) or 0.25 * len(reads))
    f_P, zmp = _random_case(np.random.default_rng(3), zmp_scale=1.5, horizontal=200.0)
    f_ref = distribute_contact_forces(f_P, zmp, FEET)
    quiet = project_contact_forces(f_ref, FEET, CFG, shortcut=False)
    assert not reads and np.isnan(quiet.cpu_s)
    logged = project_contact_forces(f_ref, FEET, CFG.model_copy(update={"log_timing": True}), shortcut=False)
    assert len(reads) == 2 and logged.cpu_s == 0.25
    np.testing.assert_array_equal(logged.f_S, quiet.f_S)

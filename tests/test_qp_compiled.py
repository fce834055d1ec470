"""The compiled QP step (repro.control.qp.project): the problem it hands daqp is the documented one at every fallback
level, its calls of daqp's C functions answer as daqp's Python interface does (bit for bit, warm starts included),
its answers meet the KKT conditions of their level's QP, and a feasible f_ref is returned without a solve."""
import daqp
import numpy as np
import pytest

from repro.config import QpCfg
from repro.control import qp as qp_module
from repro.control.distribution import distribute_contact_forces
from repro.control.qp import (HARD_ROWS_BY_LEVEL, INF, N_LEVELS, QpWorkspace, clip_to_constraints, project_contact_forces,
                              _layout)

# both soles of model I, feet 0.18 m apart (m), as in tests/test_qp.py
FEET = np.array([[-0.05, 0.04, 0], [-0.05, 0.14, 0], [0.10, 0.14, 0], [0.10, 0.04, 0],
                 [-0.05, -0.14, 0], [-0.05, -0.04, 0], [0.10, -0.04, 0], [0.10, -0.14, 0]], dtype=float)
CFG = QpCfg(mu=0.8, cone_faces=8, fz_min=5.0)
MU_IN = CFG.mu * np.cos(np.pi / CFG.cone_faces)
FORCE_TOL = 1e-6  # N: daqp's primal tolerance (1e-6) on forces of ~100 N
SEEDS = range(8)


def _points(r, alpha):
    """alpha sole corners (one sole or both) turned by a random yaw and moved by up to 1 m."""
    yaw = r.uniform(-np.pi, np.pi)
    R = np.array([[np.cos(yaw), -np.sin(yaw)], [np.sin(yaw), np.cos(yaw)]])
    pts = FEET[:alpha].copy()
    pts[:, :2] = pts[:, :2] @ R.T + r.uniform(-1, 1, size=2)
    return pts


def _case(r, alpha, level):
    """(f_ref, points) whose QP starts at ``level``: 0 a pulling f_ref with a reachable wrench; 1 the ZMP 0.3 m
    outside the points; 2 |f_P,xy| 1.5 times the pyramid of the total normal force; 3 a total force that pulls."""
    pts = _points(r, alpha)
    c = pts[:, :2].mean(axis=0)
    N = r.uniform(300, 900)
    ang = r.uniform(-np.pi, np.pi)
    u = np.array([np.cos(ang), np.sin(ang)])
    if level == 0:  # the paper's forces near the centroid plus a change that keeps their wrench: corners pull
        f_P, zmp = np.array([*(r.normal(0, 40, size=2)), -N]), c + 0.01 * r.uniform(-1, 1, size=2)
        f_ref = distribute_contact_forces(f_P, zmp, pts)
        E = _oracle(f_ref, pts, CFG, 0)[6]
        null = np.linalg.svd(E)[2][6:]
        d = r.normal(size=len(null)) @ null
        return f_ref + (1.5 * N / alpha / np.abs(d).max() * d).reshape(alpha, 3), pts
    if level == 1:
        return distribute_contact_forces(np.array([*(r.normal(0, 40, size=2)), -N]), c + 0.3 * u, pts), pts
    if level == 2:
        return distribute_contact_forces(np.array([*(1.5 * MU_IN * N * u), -N]), c, pts), pts
    f_ref = r.normal(0, 20, size=(alpha, 3))
    f_ref[:, 2] = r.uniform(5, 50, size=alpha)  # every corner pulls
    return f_ref, pts


def _oracle(f_ref, points, cfg, level):
    """The level's QP written out from the module docstring (numpy): H, c, A (pyramid then hard rows), upper, lower,
    sense; and E, e (the wrench rows about the centroid and their targets)."""
    alpha = len(points)
    n, K = 3 * alpha, cfg.cone_faces
    p = points[:, :2] - points[:, :2].sum(axis=0) / alpha
    E = np.zeros((6, n))
    E[0, 0::3] = E[1, 1::3] = E[2, 2::3] = 1.0
    E[3, 2::3], E[4, 2::3] = p[:, 0], p[:, 1]
    E[5, 0::3], E[5, 1::3] = -p[:, 1], p[:, 0]
    x_ref = f_ref.ravel()
    e = E @ x_ref
    hard = list(HARD_ROWS_BY_LEVEL[level])
    soft = [i for i in range(6) if i not in hard]
    w = np.array([cfg.w_force if i < 3 else cfg.w_moment for i in soft])
    H = np.eye(n) + E[soft].T @ np.diag(w) @ E[soft]
    c = -x_ref - E[soft].T @ (w * e[soft])
    th = 2 * np.pi * np.arange(K) / K
    G = np.zeros((alpha * K, n))
    for j in range(alpha):
        G[j * K:(j + 1) * K, 3 * j:3 * j + 3] = np.column_stack([np.cos(th), np.sin(th), np.full(K, MU_IN if cfg is CFG
                                                                                               else cfg.mu * np.cos(np.pi / K))])
    A = np.vstack([G, E[hard]])
    upper = np.concatenate([np.tile([INF, INF, -cfg.fz_min], alpha), np.zeros(alpha * K), e[hard]])
    lower = np.concatenate([np.full(n + alpha * K, -INF), e[hard]])
    sense = np.concatenate([np.zeros(n + alpha * K, dtype=np.intc), np.full(len(hard), 5, dtype=np.intc)])
    return H, c, A, upper, lower, sense, E, e


def _buffers(ws, alpha, cfg, level):
    """The level's H, c, A, upper, lower as the compiled step left them in the workspace."""
    md = ws.models(alpha, cfg)
    n, m_max, o_H, o_c, o_A, o_up, o_lo, o_x, o_lam, _ = _layout(alpha, cfg.cone_faces)
    m_A = alpha * cfg.cone_faces + len(HARD_ROWS_BY_LEVEL[level])
    row = md.fb[level]
    return (row[o_H:o_H + n * n].reshape(n, n), row[o_c:o_c + n], row[o_A:o_A + m_A * n].reshape(m_A, n),
            row[o_up:o_up + n + m_A], row[o_lo:o_lo + n + m_A])


@pytest.mark.parametrize("alpha", [4, 8])
@pytest.mark.parametrize("level", range(N_LEVELS))
def test_each_levels_problem_is_the_documented_qp(alpha, level):
    """The cost, constraint rows and bounds the step writes for daqp equal the module docstring's QP of that level,
    to rounding (the step sums in its own order; numpy's products go to OpenBLAS)."""
    r = np.random.default_rng(10 * alpha + level)
    ws = QpWorkspace()
    for _ in SEEDS:
        f_ref, pts = _case(r, alpha, level)
        res = project_contact_forces(f_ref, pts, CFG, shortcut=False, workspace=ws)
        assert res.level == level and res.exitflag == 1
        H, c, A, upper, lower, sense, E, e = _oracle(f_ref, pts, CFG, level)
        got = _buffers(ws, alpha, CFG, level)
        for name, a, b in zip(("H", "c", "A", "upper", "lower"), got, (H, c, A, upper, lower)):
            finite = np.abs(b) < INF
            np.testing.assert_allclose(a, b, rtol=1e-13, atol=1e-12 * max(1.0, np.abs(b[finite]).max(initial=0.0)),
                                       err_msg=name)


@pytest.mark.parametrize("alpha", [4, 8])
@pytest.mark.parametrize("level", range(N_LEVELS))
def test_answers_equal_daqps_python_interface_on_the_documented_qp(alpha, level):
    """Seeded random problems of every level: the step's forces equal ``daqp.solve`` (the Python interface, cold) of
    the documented QP to daqp's tolerance, both optimal."""
    r = np.random.default_rng(100 + 10 * alpha + level)
    for _ in SEEDS:
        f_ref, pts = _case(r, alpha, level)
        res = project_contact_forces(f_ref, pts, CFG, shortcut=False)
        H, c, A, upper, lower, sense, _, _ = _oracle(f_ref, pts, CFG, level)
        x, _, exitflag, _ = daqp.solve(H, c, A, upper, lower, sense)
        assert res.level == level and res.exitflag == 1 and exitflag == 1
        np.testing.assert_allclose(res.f_S.ravel(), x, atol=FORCE_TOL)


@pytest.mark.parametrize("alpha", [4, 8])
@pytest.mark.parametrize("level", range(N_LEVELS))
def test_answers_meet_the_kkt_conditions_of_their_level(alpha, level):
    """x is optimal for its level's QP: primal feasible (hard rows, n_j >= fz_min, the pyramid, to 1e-6 N), and
    H x + c = -A_act' lambda with lambda >= 0 on the active inequalities (least squares on the active set; the
    residual below 1e-6 of the gradient's scale). A wrong sign of a cost term or a bound fails this."""
    r = np.random.default_rng(200 + 10 * alpha + level)
    n = 3 * alpha
    for _ in SEEDS:
        f_ref, pts = _case(r, alpha, level)
        res = project_contact_forces(f_ref, pts, CFG, shortcut=False)
        assert res.level == level
        H, c, A, upper, lower, sense, _, _ = _oracle(f_ref, pts, CFG, level)
        x = res.f_S.ravel()
        rows = np.vstack([np.eye(n)[2::3], A])  # f_z <= -fz_min, G x <= 0, hard rows = e_h
        b = np.concatenate([upper[2:n:3], upper[n:]])
        eq = np.concatenate([np.zeros(alpha, dtype=bool), sense[n:] == 5])
        slack = rows @ x - b
        scale = np.abs(rows).sum(axis=1) * np.abs(x).max()
        assert (np.abs(slack[eq]) <= FORCE_TOL * scale[eq] + FORCE_TOL).all()
        assert (slack[~eq] <= FORCE_TOL).all()
        active = eq | (slack > -1e-6 * (1.0 + scale))
        g = H @ x + c
        lam, *_ = np.linalg.lstsq(rows[active].T, -g, rcond=None)
        resid = rows[active].T @ lam + g
        tol = 1e-6 * (1.0 + np.abs(g).max() + np.abs(c).max())
        assert np.abs(resid).max() <= tol
        assert (lam[~eq[active]] >= -tol).all()


def test_warm_started_ticks_answer_as_daqp_model_bit_for_bit():
    """A slowly moving wrench through levels 0, 1 and 2: each tick's forces and daqp iterations equal those of a
    ``daqp.Model`` per level fed the same data through its Python interface (``update`` with the arrays that changed
    on a warm model, all of them and the senses on a cold one; ``solve``): the C structs and calls are daqp's own."""
    ws = QpWorkspace()
    md = ws.models(8, CFG)
    n, m_max, o_H, o_c, o_A, o_up, o_lo, o_x, o_lam, _ = _layout(8, CFG.cone_faces)
    mirror, warm = {}, {}
    for level in range(N_LEVELS):  # set up as the workspace's models were: from the template data
        H, c, A, up, lo = (a.copy() for a in _buffers(ws, 8, CFG, level))
        m = len(up)
        sense = md.ib32[level, 2 * qp_module.W_SENSE:2 * qp_module.W_SENSE + m].copy()
        mirror[level] = (daqp.Model(), sense)
        mirror[level][0].setup(H, c, A, up, lo, sense.copy())
        warm[level] = False
    levels = set()
    for t in np.linspace(0.0, 1.0, 300):
        N = 600.0
        f_P = np.array([80.0 * np.sin(6 * t) + (700.0 if 0.45 < t < 0.5 else 0.0), 40.0 * np.cos(5 * t), -N])
        zmp = np.array([0.025 + 0.12 * np.sin(4 * t), 0.2 * np.sin(3 * t)])
        f_ref = distribute_contact_forces(f_P, zmp, FEET)
        res = project_contact_forces(f_ref, FEET, CFG, shortcut=False, workspace=ws)
        level = res.level
        levels.add(level)
        H, c, A, up, lo = (a.copy() for a in _buffers(ws, 8, CFG, level))
        model, sense = mirror[level]
        if warm[level]:
            model.update(H=H if level > 0 else None, f=c, A=A if level == 0 else None, bupper=up, blower=lo)
        else:
            model.update(H=H, f=c, A=A, bupper=up, blower=lo, sense=sense.copy())
        x, _, exitflag, info = model.solve()
        warm[level] = exitflag == 1
        assert exitflag == res.exitflag == 1
        assert np.array_equal(x, res.f_S.ravel()) and info["iterations"] == res.iterations
    assert levels == {0, 1, 2}


@pytest.mark.parametrize("seed", SEEDS)
def test_feasible_paper_forces_are_returned_as_they_are_without_a_solve(seed):
    """The shortcut: forces that push and lie in the pyramid come back bit for bit, no daqp call (0 iterations, no
    model data written, no warm flag changed)."""
    r = np.random.default_rng(300 + seed)
    pts = _points(r, 8)
    f_ref = distribute_contact_forces(np.array([*(r.normal(0, 30, size=2)), -r.uniform(400, 900)]),
                                      pts[:, :2].mean(axis=0) + 0.01 * r.uniform(-1, 1, size=2), pts)
    assert f_ref[:, 2].max() <= -CFG.fz_min
    ws = QpWorkspace()
    md = ws.models(8, CFG)
    before = md.fb.copy(), md.ctl.copy()
    res = project_contact_forces(f_ref, pts, CFG, workspace=ws)
    assert np.array_equal(res.f_S, f_ref) and (res.level, res.exitflag, res.iterations) == (0, 1, 0)
    assert np.array_equal(md.fb, before[0]) and np.array_equal(md.ctl, before[1])
    solved = project_contact_forces(f_ref, pts, CFG, shortcut=False, workspace=ws)
    assert solved.iterations >= 1 and np.allclose(solved.f_S, f_ref, atol=FORCE_TOL)


@pytest.mark.parametrize("level", range(N_LEVELS))
def test_a_call_without_workspace_gives_a_new_workspaces_answer_bit_for_bit(level):
    """``workspace=None`` solves in the shared cold workspace (``_COLD``), marked cold first: the same bits and
    iterations as a workspace made for the call, at every level, after calls that warmed it."""
    r = np.random.default_rng(400 + level)
    for _ in SEEDS:
        f_ref, pts = _case(r, 8, level)
        shared = project_contact_forces(f_ref, pts, CFG, shortcut=False)
        new = project_contact_forces(f_ref, pts, CFG, shortcut=False, workspace=QpWorkspace())
        assert np.array_equal(shared.f_S, new.f_S) and shared.iterations == new.iterations
        assert shared.level == new.level == level


@pytest.mark.parametrize("seed", SEEDS)
def test_clipped_forces_push_and_lie_in_the_pyramid(seed):
    """Level 4's clip: any forces come out with n_j >= fz_min and inside the pyramid; forces already there keep
    their tangential part."""
    r = np.random.default_rng(500 + seed)
    f = r.normal(0, 200, size=(8, 3))
    out = clip_to_constraints(f, CFG)
    n = -out[:, 2]
    assert (n >= CFG.fz_min).all()
    th = 2 * np.pi * np.arange(CFG.cone_faces) / CFG.cone_faces
    assert ((out[:, :2] @ np.vstack([np.cos(th), np.sin(th)])) <= MU_IN * n[:, None] + 1e-9).all()
    inside = np.hypot(f[:, 0], f[:, 1]) <= MU_IN * np.maximum(-f[:, 2], CFG.fz_min)
    assert np.array_equal(out[inside, :2], f[inside, :2])

"""The passivity certificate (repro.passivity) and the return map's slope (repro.return_map).

Runs: one short standing run pushed below its survival limit (80 N for 0.1 s; the shipped 200 N
falls), and the same run with eq. 12's joint damping made negative through a test-only patch of
``repro.control.controller.joint_damping`` (the schema keeps ``ge=0``). Python loop, 1.0 s each.
"""
from __future__ import annotations

import json
import shutil

import numpy as np
import pandas as pd
import pytest
from typer.testing import CliRunner

from repro.cli import app
from repro.config import load_config
from repro.control import controller as controller_module
from repro.control.rotations import matrix_from_rpy, rotation_error
from repro.passivity import certify_run, rotation_vectors, settling_time
from repro.return_map import pairs, slope
from repro.run import run_config
from repro.traces import read_trace, write_trace

PUSHED = ["duration=1.0", "sim.loop=python", "scenario.push_force=80", "scenario.push_start=0.5"]


@pytest.fixture(scope="module")
def pushed_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("passivity") / "stand_push80"
    res = run_config(load_config("configs/stand_push.yaml", PUSHED), out)
    assert res.status == "ok"
    return out


@pytest.fixture(scope="module")
def zeroed_run(pushed_run, tmp_path_factory):
    """The pushed run with its push columns zeroed: nothing supplies the push's energy."""
    out = tmp_path_factory.mktemp("passivity") / "zeroed"
    out.mkdir()
    shutil.copy(pushed_run / "meta.json", out / "meta.json")
    tr = read_trace(pushed_run / "trace.csv")
    tr[["push_x", "push_y", "push_z"]] = 0.0
    write_trace(out / "trace.csv", list(tr.columns), tr.to_numpy())
    return out


def test_a_standing_run_pushed_below_its_survival_limit_is_passive(pushed_run):
    s = certify_run(pushed_run).summary
    assert s["passive"], s
    assert s["push_work_J"] > 0.1  # the push did supply energy (J) ...
    assert s["D_end_J"] > 0.5 * s["supply_total_J"]  # ... and the controller dissipated most of it


def test_zeroed_push_columns_are_not_passive(pushed_run, zeroed_run):
    good, bad = certify_run(pushed_run).summary, certify_run(zeroed_run).summary
    assert not bad["passive"]
    # the deficit is the push's work, far outside the tolerance
    assert bad["min_D_J"] < -0.3 * good["push_work_J"]
    assert -bad["min_D_J"] > 100 * bad["tolerance_J"]
    assert 0.5 <= bad["t_min_D_s"] <= 1.0


def test_a_book_that_does_not_close_decides_nothing(pushed_run, tmp_path):
    """The pushed run with 10 kJ/s of joint work that no energy change matches: tol grows past S, so no verdict."""
    out = tmp_path / "open_book"
    out.mkdir()
    shutil.copy(pushed_run / "meta.json", out / "meta.json")
    tr = read_trace(pushed_run / "trace.csv")
    tr["work_joints"] = tr.work_joints + 1e4 * tr.t
    write_trace(out / "trace.csv", list(tr.columns), tr.to_numpy())
    good, bad = certify_run(pushed_run).summary, certify_run(out).summary
    assert good["passive"] and good["conclusive"]
    assert bad["margin_J"] >= 0  # D and its slack are untouched: only the tolerance grew ...
    assert not bad["conclusive"] and not bad["passive"]  # ... past the storage, so it decides nothing
    assert good["between_exchanges"]["passive"] and not bad["between_exchanges"]["passive"]
    assert bad["cause"].startswith("inconclusive")


def test_negative_joint_damping_is_not_passive(tmp_path, monkeypatch):
    """Eq. 12's -D q' with D < 0 injects energy: the certificate must see it (and the correct run not)."""
    real = controller_module.joint_damping
    monkeypatch.setattr(controller_module, "joint_damping", lambda robot, damping: -3.0 * real(robot, damping))
    out = tmp_path / "negative_damping"
    res = run_config(load_config("configs/stand_push.yaml", PUSHED), out)
    s = certify_run(out).summary
    assert not s["passive"], (res.status, res.t_end, s)
    assert s["margin_J"] < -s["tolerance_J"]  # beyond the tolerance by more than the tolerance itself
    assert s["cause"].startswith("internal motion")  # the joints' channel, not the CoM's


def test_cli_says_passive_and_not(pushed_run, zeroed_run, tmp_path):
    runner = CliRunner()
    ok = runner.invoke(app, ["passivity", str(pushed_run), "--json", str(tmp_path / "c.json")])
    assert ok.exit_code == 0 and "passive: true" in ok.stdout
    c = json.loads((tmp_path / "c.json").read_text())
    for key in ("passive", "min_D_J", "t_min_D_s", "margin_J", "tolerance_J", "windows", "cause"):
        assert key in c
    bad = runner.invoke(app, ["passivity", str(zeroed_run)])
    assert bad.exit_code == 1 and "passive: false" in bad.stdout and "cause:" in bad.stdout
    assert runner.invoke(app, ["passivity", str(tmp_path / "nothing")]).exit_code == 2


def test_rotation_vectors_match_rotation_error_at_ten_seeded_rotations():
    rng = np.random.default_rng(0)
    a, b = rng.uniform(-1.2, 1.2, (10, 3)), rng.uniform(-1.2, 1.2, (10, 3))
    R, Rd = np.array([matrix_from_rpy(x) for x in a]), np.array([matrix_from_rpy(x) for x in b])
    want = np.array([rotation_error(x, y) for x, y in zip(R, Rd)])
    assert np.allclose(rotation_vectors(R, Rd), want, atol=1e-12)


def test_settling_time_is_five_time_constants_of_the_ground_mode():
    cfg = {"sim": {"contact": {"model": "corner_springs", "damping": 300.0}}}
    assert settling_time(cfg, 75.0) == pytest.approx(5 * 2 * 75.0 / (8 * 300.0))  # 0.3125 s
    assert settling_time({"sim": {"contact": {"model": "dart"}}}, 75.0) == 0.0


@pytest.mark.parametrize("lam", [1.0, 0.5])
def test_return_map_slope_recovers_a_known_map(lam):
    rows = []
    for f, d0 in ((-100, -0.1), (-50, -0.05), (50, 0.06), (100, 0.12)):
        d = d0
        for k in range(10):
            rows.append(("g", f, k, d, True, "ok"))
            d = lam * d
    tab = pd.DataFrame(rows, columns=["gait", "push_N", "k", "delta", "after_push", "status"])
    s = slope(pairs(tab, "g"), "g")
    assert s.slope == pytest.approx(lam)
    assert s.lo == pytest.approx(lam) and s.hi == pytest.approx(lam)


def test_a_reference_switched_off_and_on_is_not_counted_as_a_certificate():
    """Known limit (docs/passivity.md): the supply of a CoM reference that is NaN in some rows and
    comes back on is booked as a jump from 0. On the stored hopping run that is 1.18 MJ of supply,
    so the certificate's margin is positive for a bookkeeping reason; it must not count as a claim."""
    import json

    import pandas as pd

    from repro.passivity import passivity_metrics
    from repro.regress import REFERENCE_DIR

    trace = pd.read_csv(REFERENCE_DIR / "hopping.csv.gz")
    from repro.model.robot import load_robot

    meta = json.loads((REFERENCE_DIR / "hopping.json").read_text())  # its resolved config
    meta["total_mass"] = load_robot(meta["config"]["model"]).mass
    (m,) = passivity_metrics(trace, meta)
    assert m.passed is None and "not evidence" in m.note
    steady = trace.copy()
    steady["com_z_des"] = steady["com_z_des"].ffill().bfill()  # the reference never off: a claim again
    (m2,) = passivity_metrics(steady, meta)
    assert m2.passed is not None

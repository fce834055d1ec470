"""A researcher's first hour (issue 27): ad-hoc commands write next to the run, `repro check` gives any run's
claims table, configs that cannot run as written are refused, and messages read as sentences."""
import json
import shutil
from pathlib import Path

import pytest
from typer.testing import CliRunner

from repro.cli import app
from repro.config import load_config
from repro.errors import ConfigError
from repro.run import REPO_ROOT, run_config

runner = CliRunner()
SQUAT = REPO_ROOT / "configs" / "squat.yaml"
SHIPPED = ("figures", "runs", "data")


def _tree(root: Path) -> dict:
    """{path: (size, mtime_ns)} of every file under the repository's shipped folders (runs/studies/ left out:
    a sweep a developer runs at the same time writes there)."""
    out = {}
    for top in SHIPPED:
        for p in (root / top).rglob("*"):
            if p.is_file() and not p.is_relative_to(root / "runs" / "studies"):
                st = p.stat()
                out[str(p.relative_to(root))] = (st.st_size, st.st_mtime_ns)
    return out


@pytest.fixture(scope="module")
def squat_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("first") / "squat"
    run_config(load_config(SQUAT, ["duration=1.2"]), out)
    return out


def test_plot_writes_next_to_the_run_and_never_into_the_shipped_figures(squat_run):
    before = _tree(REPO_ROOT)
    res = runner.invoke(app, ["plot", "squat", "--run", str(squat_run)])
    assert res.exit_code == 0, res.output
    assert sorted(p.name for p in (squat_run / "figures").iterdir()) == ["fig6_squat_frames.png", "fig7_squat.png"]
    assert _tree(REPO_ROOT) == before


def test_plot_without_a_run_is_refused_and_says_how_to_make_one():
    before = _tree(REPO_ROOT)
    res = runner.invoke(app, ["plot", "squat"])
    assert res.exit_code == 2 and "--run DIR is required" in res.output and "repro run configs/squat.yaml" in res.output
    assert _tree(REPO_ROOT) == before


def test_plot_of_a_project_experiment_says_why_there_is_no_figure():
    res = runner.invoke(app, ["plot", "stand_push", "--run", "x"])
    assert res.exit_code == 2 and "project experiment with no paper figure" in res.output
    assert "unknown figure" not in res.output


def test_regress_reruns_into_a_temporary_folder_or_into_runs_dir(tmp_path):
    before = _tree(REPO_ROOT)
    res = runner.invoke(app, ["regress", "squat", "--duration", "0.3"])
    assert res.exit_code == 0, res.output
    assert _tree(REPO_ROOT) == before  # nothing in runs/ (or anywhere shipped)
    res = runner.invoke(app, ["regress", "squat", "--duration", "0.3", "--runs", str(tmp_path / "r")])
    assert res.exit_code == 0 and (tmp_path / "r" / "squat" / "trace.csv").is_file()


def test_check_prints_the_claims_and_exits_by_them(squat_run, tmp_path):
    """The 1.2 s run fails the 10 s status claim: exit 1, the table says NO, the JSON says the same."""
    res = runner.invoke(app, ["check", str(squat_run), "--json", str(tmp_path / "c.json")])
    assert res.exit_code == 1, res.output
    out = res.output
    assert "claim" in out and "sanity check (not counted)" in out and "verdict: not reproduced" in out
    assert out.index("com_z vs com_z_des correlation") < out.index("sanity check (not counted)") < out.index("Newton check")
    data = json.loads((tmp_path / "c.json").read_text())
    assert data["passed"] is False and data["verdict"] == "not reproduced"
    assert data["claims"][0]["name"].startswith("run completed") and data["claims"][0]["met"] is False
    assert {m["name"] for m in data["sanity_checks"]} >= {"Newton check, max over 0.1 s windows"}


def test_check_exits_0_on_the_shipped_reach_whose_claims_all_hold(tmp_path):
    """The whole 22 s reach (compiled, a few seconds): every Figs. 9-10 claim holds, so `repro check` exits 0."""
    run = tmp_path / "reach"
    run_config(load_config(REPO_ROOT / "configs" / "reach.yaml"), run)
    res = runner.invoke(app, ["check", str(run)])
    assert res.exit_code == 0, res.output
    assert "verdict: reproduced (" in res.output and "NO " not in res.output


def test_check_names_a_missing_claim_run_and_how_to_make_it(tmp_path):
    """Fig. 12's claims need the same config at other speeds: without them the claims fail and say how."""
    from repro.check import check_run, render

    run = tmp_path / "sw"
    run_config(load_config(REPO_ROOT / "configs" / "speed_walking.yaml", ["duration=0.05", "sim.loop=compiled"]), run)
    res = check_run(run)
    assert set(res.missing) == {"speed0.7", "speed1.3"} and res.passed is False
    text = render(res, "configs/speed_walking.yaml")
    assert f"--out {run}+speed0.7 --set scenario.speed=0.7" in text


def test_check_of_a_folder_without_a_run_is_bad_input(tmp_path):
    res = runner.invoke(app, ["check", str(tmp_path)])
    assert res.exit_code == 2 and "trace.csv: not found" in res.output and len(res.output.strip().splitlines()) == 1


@pytest.mark.parametrize("key, value, says", [
    ("sim.control_period", "0.0007", "sim.control_period = 0.0007: must be a whole multiple of sim.physics_step = 0.0005 s"),
    ("sim.log_period", "0.0052", "sim.log_period = 0.0052: must be a whole multiple"),
    ("sim.control_period", "0.0003", "the shortest is 0.0005 s"),
])
def test_a_period_that_is_not_a_whole_number_of_steps_is_refused(key, value, says):
    with pytest.raises(ConfigError, match=says.replace(".", r"\.").replace("(", r"\(")):
        load_config(SQUAT, [f"{key}={value}"])


@pytest.mark.parametrize("override, says, never", [
    ("controller.com=5", "controller.com = 5: must be a section of keys, not a value", "instance of"),
    ("scenario.type=dance", "scenario.type = 'dance': not a scenario type (known: hopping, reach, reach_hands, running, squat, stand_push, walking)",
     "Input tag"),
])
def test_messages_read_as_sentences_about_the_input(override, says, never, tmp_path):
    res = runner.invoke(app, ["run", str(SQUAT), "--out", str(tmp_path / "o"), "--set", override])
    assert res.exit_code == 2 and says in res.output and never not in res.output
    assert not (tmp_path / "o").exists()


def test_regress_names_what_changed_in_the_config_and_ignores_new_default_fields():
    from repro.regress import config_changes

    ref = {"duration": 10.0, "controller": {"com": {"kp_z": 5000.0}}}
    now = {"duration": 10.0, "controller": {"com": {"kp_z": 500.0, "new_field": 1.0}}, "seed": 0}
    assert config_changes(ref, now) == ["controller.com.kp_z: 5000.0 -> 500.0"]
    assert config_changes(ref, {"duration": 10.0, "controller": {"com": {"kp_z": 5000.0, "x": 1}}}) == []
    assert config_changes(None, now) is None

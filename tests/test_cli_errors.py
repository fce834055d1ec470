"""Bad input: one line naming the file and the field, exit code 2, nothing written."""
from pathlib import Path

import pytest
from typer.testing import CliRunner

from repro.cli import app

SQUAT = Path(__file__).resolve().parent.parent / "configs" / "squat.yaml"
runner = CliRunner()


def _broken(tmp_path, old, new):
    p = tmp_path / "cfg.yaml"
    text = SQUAT.read_text()
    assert old in text
    p.write_text(text.replace(old, new))
    return p


CASES = [
    ("unknown key", lambda d: (_broken(d, "  kp_z: 5000.0", "  kp_zz: 5000.0"), []), "controller.com.kp_zz"),
    ("wrong type", lambda d: (_broken(d, "duration: 10.0", "duration: ten"), []), "duration"),
    ("impossible value", lambda d: (_broken(d, "kp_z: 5000.0", "kp_z: -50"), []), "controller.com.kp_z"),
    ("impossible amplitude", lambda d: (_broken(d, "z_amplitude: 0.05", "z_amplitude: 0"), []), "scenario.z_amplitude"),
    ("unparsable", lambda d: (_broken(d, "duration: 10.0", "duration: [10.0"), []), "not valid YAML"),
    ("missing file", lambda d: (d / "nope.yaml", []), "config file not found"),
    ("bad --set path", lambda d: (SQUAT, ["controller.com.nope=3"]), "controller.com.nope"),
    ("bad --set value", lambda d: (SQUAT, ["sim.physics_step=-1"]), "sim.physics_step"),
    # every number finite and a number (issue 22): NaN, inf, booleans, overflowing text
    ("--set inf", lambda d: (SQUAT, ["duration=inf"]), "duration"),
    ("--set .inf", lambda d: (SQUAT, ["controller.com.kp_z=.inf"]), "controller.com.kp_z"),
    ("--set -.inf", lambda d: (SQUAT, ["controller.gaf.fz_min=-.inf"]), "controller.gaf.fz_min"),
    ("--set nan", lambda d: (SQUAT, ["controller.com.kp_z=.nan"]), "controller.com.kp_z"),
    ("--set 1e400", lambda d: (SQUAT, ["controller.com.kd_z=1e400"]), "controller.com.kd_z"),
    ("--set true for a number", lambda d: (SQUAT, ["controller.com.kp_z=true"]), "controller.com.kp_z"),
    ("--set true for an int", lambda d: (SQUAT, ["controller.qp.cone_faces=true"]), "controller.qp.cone_faces"),
    ("--set true in a list", lambda d: (SQUAT, ["initial.com_velocity=[0, true, 0]"]), "initial.com_velocity.1"),
    ("file .nan", lambda d: (_broken(d, "kp_z: 5000.0", "kp_z: .nan"), []), "controller.com.kp_z"),
    ("file .inf", lambda d: (_broken(d, "duration: 10.0", "duration: .inf"), []), "duration"),
    ("file boolean", lambda d: (_broken(d, "z_amplitude: 0.05", "z_amplitude: yes"), []), "scenario.z_amplitude"),
    ("duration beyond an hour", lambda d: (SQUAT, ["duration=1e9"]), "duration"),
    ("scenario type a list", lambda d: (SQUAT, ["scenario.type=[]"]), "scenario.type"),
    ("physics step too small to end", lambda d: (SQUAT, ["sim.physics_step=1.0e-9"]), "sim.physics_step"),
]


@pytest.mark.parametrize("name,make,field", CASES, ids=[c[0] for c in CASES])
def test_bad_input_exits_2_with_one_line_and_writes_nothing(tmp_path, name, make, field):
    cfg, sets = make(tmp_path)
    out = tmp_path / "out"
    args = ["run", str(cfg), "--out", str(out)] + sum((["--set", s] for s in sets), [])
    res = runner.invoke(app, args)
    assert res.exit_code == 2, res.output
    lines = [ln for ln in res.output.strip().splitlines() if ln.strip()]
    assert len(lines) == 1, res.output
    assert str(cfg) in lines[0] and field in lines[0]
    assert not out.exists()


def test_list_names_every_shipped_config_in_its_group_with_its_commands():
    res = runner.invoke(app, ["list"])
    assert res.exit_code == 0
    lines = res.output.splitlines()
    names = {ln.split()[0] for ln in lines if ln.startswith("  ") and not ln.strip().startswith("repro")}
    assert names == {p.stem for p in SQUAT.parent.glob("*.yaml")}
    paper, experiments = lines.index("paper figures:"), lines.index("project experiments (no paper figure):")
    assert paper < [i for i, ln in enumerate(lines) if ln.split()[:1] == ["squat"]][0] < experiments
    stand = [i for i, ln in enumerate(lines) if ln.split()[:1] == ["stand_push"]][0]
    assert stand > experiments and "no plot: not a paper figure" in lines[stand + 1]
    for name in ("squat", "reach", "push_walking", "speed_walking", "squat_full_body"):  # each says how to plot it
        assert f"repro plot {name} --run DIR" in res.output


@pytest.mark.parametrize("grid", ["controller.com.kp_z=100,.inf", "controller.com.kp_z=100,.nan",
                                  "controller.com.kp_z=true,100", "duration=1,inf"])
def test_a_non_finite_or_boolean_grid_value_is_refused_before_any_cell_runs(tmp_path, grid):
    out = tmp_path / "sweep"
    res = runner.invoke(app, ["sweep", str(SQUAT), "--grid", grid, "--out", str(out)])
    assert res.exit_code == 2, res.output
    lines = [ln for ln in res.output.strip().splitlines() if ln.strip()]
    assert len(lines) == 1 and str(SQUAT) in lines[0] and grid.split("=")[0] in lines[0], res.output
    assert not out.exists()

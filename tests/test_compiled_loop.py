"""The compiled loop (sim.loop: compiled) against the reference Python loop, on whole runs.

A regression guard, not evidence: it holds one copy of the code to another. The evidence that the laws
are right is physical (tests/test_terms.py, whose sign mutations `make mutations` catches in both loops)
and symbolic (`repro verify`).
"""
import subprocess
import sys

import numpy as np
import pytest

from repro.config import load_config
from repro.errors import ConfigError
from repro.run import REPO_ROOT, run_config
from repro.scenarios.walking import Walking
from repro.traces import read_trace

SQUAT = REPO_ROOT / "configs" / "squat.yaml"
REACH = REPO_ROOT / "configs" / "reach.yaml"
PUSH_WALKING = REPO_ROOT / "configs" / "push_walking.yaml"
SPEED_WALKING = REPO_ROOT / "configs" / "speed_walking.yaml"


def _run(tmp_path, name, loop, duration=1.0, extra=(), config=SQUAT):
    cfg = load_config(config, [f"duration={duration}", f"sim.loop={loop}", *extra])
    res = run_config(cfg, tmp_path / name)
    return res, read_trace(tmp_path / name / "trace.csv")


@pytest.fixture(scope="module")
def squat_pair(tmp_path_factory):
    """1.5 s of the squat (the ramp and half a squat period) in both loops."""
    tmp = tmp_path_factory.mktemp("loops")
    return _run(tmp, "python", "python", 1.5), _run(tmp, "compiled", "compiled", 1.5)


def test_compiled_squat_writes_the_reference_loops_columns(squat_pair):
    """Same columns, same log grid, same status."""
    (rp, tp), (rc, tc) = squat_pair
    assert list(tc.columns) == list(tp.columns)
    np.testing.assert_array_equal(tc["t"].to_numpy(), tp["t"].to_numpy())
    assert rc.status == rp.status == "ok"


def _worst(tp, tc, pattern):
    """Largest |compiled - Python| over the columns whose names start with ``pattern``."""
    cols = [c for c in tp.columns if c.startswith(pattern)]
    return float(np.nanmax(np.abs(tc[cols].to_numpy() - tp[cols].to_numpy())))


def _assert_within(tp, tc, bounds: dict) -> None:
    """Every column group's largest |compiled - Python| at most its bound (name prefix -> bound, the group's unit)."""
    over = {p: (w, b) for p, b in bounds.items() if not (w := _worst(tp, tc, p)) <= b}
    assert not over, f"over their bounds (worst, bound): {over}"


def test_compiled_squat_follows_the_python_loop_to_rounding(squat_pair):
    """After 1.5 s the two loops' CoM, torso, torques and forces agree far inside the regression tolerances.

    The two compute the same laws with different rounding (numba's loops vs numpy's BLAS), so they
    start equal to ~1e-15 and drift apart as two runs of the closed loop do. Measured over 1.5 s
    (the trace's 10 significant digits included): CoM 1.4e-9 m and m/s, torso 2e-10 rad, torques
    5.8e-7 N m, ground force 3e-5 N (the 1e5 N/m corner springs turn 1e-10 m into 1e-5 N), ZMP
    2.9e-9 m, energy and works 2e-8 J. Each bound is 10 x that; the regression tolerances
    (data/reference/tolerances.yaml) are 1e5-1e6 x larger.
    """
    (_, tp), (_, tc) = squat_pair
    _assert_within(tp, tc, {"com_": 1.5e-8, "torso_": 2e-9, "tau_": 6e-6, "grf_": 3e-4, "zmp_": 3e-8,
                            "energy_change": 2e-7, "work_": 2e-7, "pull_corners": 0, "cone_violations": 0})
    # and the run does something: the squat moves the CoM by centimetres
    assert np.ptp(tc["com_z"].to_numpy()) > 0.01


@pytest.fixture(scope="module")
def reach_pair(tmp_path_factory):
    """2.5 s of configs/reach.yaml (the CoM shift on both feet, the lift, the first 0.5 s of the reach) in both loops."""
    tmp = tmp_path_factory.mktemp("reach")
    return _run(tmp, "python", "python", 2.5, config=REACH), _run(tmp, "compiled", "compiled", 2.5, config=REACH)


def test_compiled_reach_follows_the_python_loop_to_rounding(reach_pair):
    """The floating points (eqs. 14-15, 20) in the compiled loop: the reach agrees with the Python loop's.

    Measured over 2.5 s (support both feet, then the left; the right sole's corners floating from
    1.5 s): CoM 1.4e-9 m and m/s, torso 2e-10 rad, torques 3e-7 N m, ground force 2.2e-5 N, ZMP
    4.9e-10 m, the swing sole 2.2e-10 m and rad, its target 0, energy 1e-8 J and works 4.9e-8 J (the
    trace's 10 significant digits). Each bound is 10 x that. Over 3 s: CoM 1.4e-9, torques 5.6e-7,
    ground force 2.2e-5; over the full 22 s the compiled run's largest deviation from
    data/reference/reach.csv.gz (made by the Python loop) is 3.3e-6 of its column's tolerance.
    """
    (rp, tp), (rc, tc) = reach_pair
    assert rc.status == rp.status == "ok" and rc.meta["loop"] == "compiled"
    assert list(tc.columns) == list(tp.columns)
    _assert_within(tp, tc, {"com_": 1.4e-8, "torso_": 2e-9, "tau_": 3e-6, "grf_": 2.2e-4, "zmp_": 5e-9,
                            "rfoot_": 2.2e-9, "swing_": 0, "energy_change": 1e-7, "work_": 5e-7,
                            "base_": 1.3e-8,  # m, quaternion, rad (measured 1.24e-9: the base's frame pinned)
                            "pull_corners": 0, "cone_violations": 0})
    # and the run lifts the right sole: off the ground, 5 cm up, on the left foot alone
    late = tc[tc.t >= 2.2]
    assert (late.rfoot_contact == 0).all() and (late.lfoot_contact == 1).all()
    assert late.rfoot_z.min() - tc.rfoot_z.iloc[0] > 0.05


def test_compiled_runs_are_byte_identical(tmp_path):
    """The same config twice in the compiled loop: the same trace, byte for byte."""
    _run(tmp_path, "a", "compiled", 0.3)
    _run(tmp_path, "b", "compiled", 0.3)
    assert (tmp_path / "a" / "trace.csv").read_bytes() == (tmp_path / "b" / "trace.csv").read_bytes()


def test_unsupported_configs_are_refused_naming_the_field(tmp_path):
    """A config the compiled loop does not run (a perturbation that gives the controller its own model) is a
    ConfigError at load time, naming the file and the field."""
    path, field = SQUAT, "perturb.mass_scale = 0.9"
    with pytest.raises(ConfigError, match=f"{path}: sim.loop = compiled does not support {field}".replace(".", r"\.")):
        load_config(path, ["sim.loop=compiled", "perturb.mass_scale=0.9"])


@pytest.fixture(scope="module")
def dart_pair(tmp_path_factory):
    """0.6 s of the full-body squat on DART's constraint contact in both loops."""
    tmp = tmp_path_factory.mktemp("dart")
    full_body = REPO_ROOT / "configs" / "squat_full_body.yaml"
    return (_run(tmp, "python", "python", 0.6, config=full_body), _run(tmp, "compiled", "compiled", 0.6, config=full_body))


def test_compiled_loop_runs_dart_contact(dart_pair):
    """DART's contact in the compiled loop: the logged ground force is DART's, read after each step, and obeys
    Newton's law over the last 0.3 s (mean grf_z = m (g + change of com_vz / 0.3 s) within 1 %; both soles
    flagged), and the CoM follows the Python loop's to 0.1 mm (measured 5e-5 m over the shipped 10 s). A loop that
    kept the corner springs' forces would log about 0 N (the soles sit 10 um in the ground, where the springs carry
    1 N each), one that dropped the contact readout would log the first step's forces throughout."""
    (rp, tp), (rc, tc) = dart_pair
    assert rp.status == rc.status == "ok" and rc.meta["loop"] == "compiled"
    late = tc[tc.t > 0.3]  # each row's grf is the mean over the log period before it
    m = rc.meta["total_mass"]
    v = tc.com_vz.values
    newton = m * (9.81 + (v[-1] - v[-len(late) - 1]) / (late.t.iloc[-1] - tc.t.values[-len(late) - 1]))
    assert abs(late.grf_z.mean() - newton) < 0.01 * newton
    assert (late.lfoot_contact == 1).all() and (late.rfoot_contact == 1).all()
    assert late.grf_z.std() > 0  # read every step, not held
    assert np.abs(tc.com_z.values - tp.com_z.values).max() < 1e-4
    assert np.isnan(tc.work_contact.iloc[1:]).all() and np.isnan(tp.work_contact.iloc[1:]).all()  # not booked (DART)


def test_floating_points_on_too_many_bodies_stop_the_compiled_run(tmp_path, monkeypatch):
    """A scenario asking for floating points on more bodies than the tick's MAX_FLOATING slots: a ConfigError."""
    from repro.control.controller import MAX_FLOATING, References
    from repro.control.swing import FloatingTarget
    from repro.scenarios.stand_push import StandPush
    z = np.zeros((1, 3))
    many = References(com=np.zeros(3), floating=[FloatingTarget("left_foot", z, z, z)] * (MAX_FLOATING + 1))
    monkeypatch.setattr(StandPush, "references", lambda self, t, sensed=None, last=None: many)
    cfg = load_config(REPO_ROOT / "configs" / "stand_push.yaml", ["sim.loop=compiled", "duration=0.01"])
    with pytest.raises(ConfigError, match=f"at t = 0.000 s: floating points on {MAX_FLOATING + 1} bodies"):
        run_config(cfg, tmp_path / "out")


def test_compiled_loop_runs_the_hands_as_floating_points(tmp_path):
    """configs/reach_hands.yaml (one sole and both hands floating, beta = 12) in the compiled loop, on the corner
    springs: over 2.5-4 s the hands' targets sweep 0.25 m and the hands
    follow them within 6 mm (measured 4.4 mm; the Python loop's reference on DART's contact, 1.8 mm). Hands left
    out of the tick would hang at their initial places, 0.25 m from the targets."""
    cfg = load_config(REPO_ROOT / "configs" / "reach_hands.yaml",
                      ["sim.loop=compiled", "sim.contact.model=corner_springs", "sim.physics_step=0.0005", "duration=4.0"])
    res = run_config(cfg, tmp_path / "out")
    assert res.status == "ok" and res.meta["loop"] == "compiled"
    d = read_trace(tmp_path / "out" / "trace.csv")
    e = d[d["t"] >= 2.5]
    hands = [f"{h}_{a}" for h in ("lhand", "rhand") for a in "xyz"]
    moved = max(float(np.abs(e[c + "_des"] - d[c + "_des"].iloc[0]).max()) for c in hands)
    err = max(float(np.abs(e[c] - e[c + "_des"]).max()) for c in hands)
    assert moved > 0.2  # m (measured 0.25 m)
    assert err < 0.006  # m (measured 4.4 mm)


def test_another_controller_runs_in_the_python_loop(tmp_path):
    """--controller with a compiled config: the other controller runs, in the Python loop, and meta.json says so."""
    cfg = load_config(SQUAT, ["sim.loop=compiled", "duration=0.05"])
    res = run_config(cfg, tmp_path / "out", controller="repro.control.custom:JointPD")
    assert res.meta["loop"] == "python" and res.meta["controller"] == "repro.control.custom:JointPD"
    assert run_config(cfg, tmp_path / "paper").meta["loop"] == "compiled"


def test_cli_refuses_an_unsupported_compiled_run_with_exit_2(tmp_path):
    out = tmp_path / "out"
    p = subprocess.run([sys.executable, "-m", "repro", "run", str(SQUAT), "--out", str(out), "--set", "sim.loop=compiled",
                        "--set", "perturb.noise_q=0.001"], capture_output=True, text=True, timeout=120)
    assert p.returncode == 2
    assert "perturb.noise_q = 0.001" in p.stderr and len(p.stderr.strip().splitlines()) == 1
    assert not out.exists()


def test_block_index_constants_name_their_arrays():
    """Each F_* / I_* constant of repro.fast.loop is the position of the array it names in FLOATS / INTS."""
    from repro.fast import loop
    for prefix, names in (("F_", loop.FLOATS), ("I_", loop.INTS)):
        consts = {k: v for k, v in vars(loop).items() if k.startswith(prefix) and isinstance(v, int)}
        assert consts == {prefix + name.upper(): i for i, name in enumerate(names)}


def test_a_compiled_run_that_falls_stops_as_the_python_loop_does(tmp_path):
    """stand_push on both feet (200 N) falls in both loops: status fell, the same reason, within one log row.

    The two agree to 1e-9 m of CoM until the fall begins at about 2.1 s (measured), where rounding
    differences grow; the fall is seen at 2.300 s compiled and 2.305 s in Python.
    """
    cfgs = [load_config(REPO_ROOT / "configs" / "stand_push.yaml", [f"sim.loop={loop}"]) for loop in ("python", "compiled")]
    (py, co) = [run_config(c, tmp_path / c.sim.loop) for c in cfgs]
    assert py.status == co.status == "fell"
    assert py.fall_reason.split()[:2] == co.fall_reason.split()[:2] == ["CoM", "height"]
    assert abs(py.t_end - co.t_end) <= 2 * cfgs[0].sim.log_period
    tp, tc = (read_trace(tmp_path / c.sim.loop / "trace.csv") for c in cfgs)
    before = tp["t"] < 2.0
    assert float(np.abs(tc["com_x"][before] - tp["com_x"][before]).max()) < 1e-8


@pytest.fixture(scope="module")
def walking_pair(tmp_path_factory):
    """2.5 s of configs/push_walking.yaml (before its first push at 4 s; 9 touchdowns) in both loops."""
    tmp = tmp_path_factory.mktemp("walking")
    return (_run(tmp, "python", "python", 2.5, config=PUSH_WALKING),
            _run(tmp, "compiled", "compiled", 2.5, config=PUSH_WALKING))


def test_compiled_walking_follows_the_python_loop_to_rounding(walking_pair):
    """Walking with the QP (controller.distribution: qp, in Python between the tick's two compiled parts) and the
    references reading the last tick's Command: the compiled loop agrees with the Python loop's.

    Measured over 2.5 s (9 support exchanges, the QP at levels 0 and 1): the differences are those of the
    trace's 10 significant digits: CoM 1e-10 m and m/s, torso 1e-11 rad, torques 1.4e-7 N m, ground force
    1e-6 N, ZMPs 1e-9 m, soles 1e-9 m and rad, swing target and eq. 14's forces 1e-7, energy 1e-8 J and works
    1e-7 J, d_xy 1e-10 m, yaw moment 1e-8 N m. Each bound is 10 x that. Over the whole run both loops fall at
    7.63 s after 26 touchdowns, the touchdowns and QP levels on the same rows; the CoM agrees to 8.5e-9 m and the
    torques to 1.9e-5 N m up to the second push (7 s; the first at 4 s included), then the differences grow
    through the fall (0.19 N m by 7.5 s, 2.3e-5 m of CoM at its end). configs/speed_walking.yaml: 12 s, 43
    touchdowns in both, CoM 1e-9 m, torques 3e-6 N m (session 7's gait: 48 touchdowns in both, CoM 1e-9 m).
    With eq. 20's sign corrected (the swing reaction now cancelled), the CoM difference over the 2.5 s is
    1.0e-9 m, 10 x the earlier gait's (the same 10-digit trace, a different chaotic gait): the CoM bound is
    3 x that, the others unchanged.
    """
    (rp, tp), (rc, tc) = walking_pair
    assert rp.status == rc.status == "ok" and rc.meta["loop"] == "compiled"
    assert list(tc.columns) == list(tp.columns)
    _assert_within(tp, tc, {"com_": 3e-9, "torso_": 1e-10, "tau_": 1.4e-6, "grf_": 1e-5,
                            "zmp_": 1e-8,  # the balance layer's ZMP included
                            "lfoot_": 1e-8, "rfoot_": 1e-8, "swing_": 1e-6, "energy_change": 1e-7, "work_": 1e-6,
                            "d_xy": 1e-9, "yaw_moment": 1e-7,
                            "base_": 1e-8})  # m, quaternion, rad (measured 1e-9 over a 0.1 rad yaw range)
    # the gait's exchanges on the same rows, and the QP columns equal
    for col in ("stance", "touchdowns", "pull_corners", "cone_violations", "qp_fallback"):
        np.testing.assert_array_equal(tc[col].to_numpy(), tp[col].to_numpy(), err_msg=col)
    assert tc.touchdowns.iloc[-1] >= 8 and set(tc.qp_fallback) == {0, 1}
    assert tc[["qp_wall_us", "qp_cpu_us", "qp_solver_us"]].isna().all().all()  # controller.qp.log_timing off


def test_compiled_speed_walking_runs_with_the_walking_columns(tmp_path):
    """configs/speed_walking.yaml (eq. 23 on the forward velocity) for 1 s compiled: it walks, with the walking
    extra columns filled from the last tick's Command, and the QP timing columns with controller.qp.log_timing."""
    res, tr = _run(tmp_path, "speed", "compiled", 1.0, ["controller.qp.log_timing=true"], config=SPEED_WALKING)
    assert res.status == "ok" and res.meta["loop"] == "compiled"
    assert list(tr.columns[-len(Walking.extra_columns):]) == list(Walking.extra_columns)
    assert tr.touchdowns.iloc[-1] >= 2
    later = tr.iloc[1:]  # the first row has no last tick: its eq. 14 forces, balance ZMP and yaw moment are NaN
    assert tr[["swing_fx", "zmp_balance_x", "yaw_moment"]].iloc[0].isna().all()
    assert np.isfinite(later[["swing_fx", "swing_fz", "zmp_balance_x", "zmp_balance_y", "yaw_moment"]]).all().all()
    assert (later.qp_wall_us > 0).all() and (later.qp_solver_us >= 0).all()


@pytest.mark.parametrize("config", [SQUAT, PUSH_WALKING], ids=["pinv", "qp"])
def test_compiled_peak_torque_is_the_largest_applied_torque_of_every_tick(tmp_path, config):
    """meta.json's peak_torque (the compiled step keeps the peaks, ``Perturbation.record`` takes them once at the
    end) is max |tau| over every control tick: logged here on every tick, pinv (``step``) and QP (``step_torques``)."""
    cfg = load_config(config, ["duration=0.3", "sim.loop=compiled", "sim.log_period=0.001"])
    res = run_config(cfg, tmp_path / "run")
    trace = read_trace(tmp_path / "run" / "trace.csv")
    tau = trace[[c for c in trace.columns if c.startswith("tau_")]]
    assert len(tau) == 301 and len(tau.columns) == len(res.meta["peak_torque"])
    # meta rounds to 1e-6 N m, the trace keeps 10 digits
    assert res.meta["peak_torque"] == {c[4:]: pytest.approx(float(np.abs(tau[c]).max()), abs=2e-6) for c in tau.columns}

"""A physical test for every control term: the quantity the term exists for, term on against term off.

Each test runs a shipped config for at most a few seconds (or steps a posed state for 0.1 s)
and measures, on the simulator's state, what the term is there to do: a CoM error, a measured
ground force or centre of pressure, a joint rate, a swing-sole error, a yaw angle or moment, a
landing position, an attitude. The term switched off (a config switch, a gain set to 0, or the
test-only switch of ``term_runs`` for eq. 13's gravity term) must leave that quantity clearly
worse; with its sign negated (``make mutations``, ``repro.mutations``) the test fails. Every bound
is the value measured on the correct program with the margin stated beside it. Each law is one
compiled kernel (repro/control/*.py) that both loops run, the Python loop on DART's kinematics and
contact, the compiled loop on its own (``sim.loop``); the runs of a term's test on both loops test the
one kernel in both settings, and its one sign mutant must fail them. The posed-state tests step the
Python loop's machinery only. Test names start with the term (``test_eq13_``, ``test_pelvis_``, ...),
which is how ``repro.mutations`` selects them.
"""
import numpy as np
import pytest

from term_runs import LOOPS, TWIST_RATE, YAW_OFFSET, pelvis_roll_pitch, posed, simulate

MASS = 75.0  # kg, model I
loops = pytest.mark.parametrize("loop", LOOPS)


def rms(x) -> float:
    return float(np.sqrt(np.mean(np.square(x))))


def at(d, t: float):
    """The trace row nearest to time t (s)."""
    return d.loc[(d.t - t).abs().idxmin()]


def stand(loop, *overrides, **kw):
    """configs/stand_push.yaml without its push: standing on both feet, the initial CoM held."""
    return simulate("stand_push", loop, "scenario.push_force=0", *overrides, **kw)


SQUAT_S, REACH_S = 2.5, 3.0  # s: the squat's references are faded in by 1 s; the reach swings from 2 s


# --- eqs. 13 and 23: the gross applied force ----------------------------------------------------

@loops
def test_eq13_gravity_compensation_holds_the_standing_height(loop):
    """Standing, the CoM height stays at its reference with M g in the GAF; without it K_PC alone sags by M g / K_PC."""
    def err(g):
        d = stand(loop, duration=1.0, gravity_compensation=g).trace
        e = d[d.t >= 0.5]
        return float((e.com_z - e.com_z_des).abs().max())

    assert err(True) < 1e-4  # m; measured 1.5e-6 m on both loops (the initial pose is at rest)
    assert err(False) > 0.1  # m; measured 0.167 m (736 N / 5000 N/m = 0.147 m, plus the bound fz_min)


@loops
def test_eq23_position_feedback_tracks_the_squat_height(loop):
    """K_PC (eq. 23's P term) on the squat's height: the RMS height error after the fade-in, with K_PC against K_PC = 0."""
    def err(*ov):
        d = simulate("squat", loop, *ov, duration=SQUAT_S).trace
        e = d[d.t >= 1.0]
        return rms(e.com_z - e.com_z_des)

    on = err()  # the shipped K_PC = 5000 N/m
    assert on < 0.0125  # m; measured 10.9 mm on both loops (15 % margin)
    assert err("controller.com.kp_z=0") > 1.4 * on  # measured 18.7 mm without (1.7x)


@loops
def test_eq23_velocity_feedback_tracks_the_squat_speed(loop):
    """K_DC (eq. 23's D term) on the squat's reference velocity: the RMS CoM speed error, with K_DC against K_DC = 0."""
    def err(*ov):
        d = simulate("squat", loop, *ov, duration=SQUAT_S).trace
        v_des = np.gradient(d.com_z_des.to_numpy(), d.t.to_numpy())  # the trace has no com_vz_des column
        m = (d.t >= 1.0).to_numpy()
        return rms(d.com_vz.to_numpy()[m] - v_des[m])

    on = err()  # the shipped K_DC = 500 N s/m
    assert on < 0.040  # m/s; measured 35.4 mm/s on both loops (13 % margin)
    assert err("controller.com.kd_z=0") > 1.5 * on  # measured 69.4 mm/s without (2.0x)


# --- eqs. 10-11: the distributed forces realise the GAF and the ZMP ------------------------------

@loops
def test_eq10_11_measured_cop_follows_the_commanded_zmp(loop):
    """On the reach the desired ZMP moves 4.2 cm sideways to the support sole and stays there on one foot: the
    simulator's centre of pressure follows it."""
    d = simulate("reach", loop, duration=REACH_S).trace
    e = d[d.t >= 0.2]
    miss = np.hypot(e.zmp_x - e.zmp_x_des, e.zmp_y - e.zmp_y_des)
    assert rms(miss) < 0.0055  # m; measured 4.5 mm on both loops (peak 15 mm at the lift-off), 20 % margin
    start, shifted = at(d, 0.2), at(d, 1.45)  # the shift over the left sole ends at 1.5 s
    assert shifted.zmp_y_des - start.zmp_y_des > 0.035  # m, the reference moved (measured 4.2 cm) ...
    assert abs(shifted.zmp_y - shifted.zmp_y_des) < 0.004  # m ... and the measured CoP with it (measured 2.2 mm)


def test_eq10_11_ground_gives_the_commanded_gaf():
    """Standing with a CoM velocity kick, the simulator's total corner force on the robot over 10-100 ms is the
    commanded GAF's reaction -f_P (mean over the same span)."""
    p = posed("stand_push", "scenario.push_force=0", "initial.com_velocity=[0.1, 0.05, 0]", seconds=0.1)
    grf = p.forces.sum(axis=1)[20:].mean(axis=0)  # N, physics steps from 10 ms
    wanted = -np.mean([c.f_P for c in p.commands[10:]], axis=0)  # N, control ticks from 10 ms
    assert abs(grf[2] - wanted[2]) < 0.005 * MASS * 9.81  # measured 1.8 N of 736 N (0.25 %), 2x margin
    assert np.abs(grf[:2] - wanted[:2]).max() < 3.0  # N; measured 1.6 N (x) and 1.3 N (y) of 5.3 and 2.6 N


# --- eq. 12: joint damping ---------------------------------------------------------------------

@loops
def test_eq12_joint_damping_stops_the_legs_internal_motion(loop):
    """A 2 rad/s twist of the legs that moves neither soles, pelvis nor CoM is seen by no other term: D q' stops it."""
    def rate(legs, torso):
        d = stand(loop, f"controller.damping.legs={legs}", f"controller.damping.torso={torso}", duration=0.5,
                  perturb="twist").trace
        dq = d[[c for c in d.columns if c.startswith("dq_")]].abs().max(axis=1)
        assert dq.iloc[0] == pytest.approx(TWIST_RATE)
        return float(dq.iloc[-1])

    assert rate(2.0, 8.0) < 0.1  # rad/s at 0.5 s; measured 0.043 rad/s on both loops (2.3x margin)
    assert rate(0.0, 0.0) > 1.0  # rad/s; measured 2.5 rad/s without the damping


# --- eqs. 14-15: the floating points ----------------------------------------------------------

@loops
def test_eq14_swing_sole_tracks_its_target(loop):
    """The reach's swing sole against its 0.2 Hz target, with eq. 14's gains against none."""
    def err(*ov):
        d = simulate("reach", loop, *ov, duration=REACH_S).trace
        e = d[d.t >= 2.2]
        return float(np.sqrt(sum((e[f"rfoot_{a}"] - e[f"swing_{a}_des"]) ** 2 for a in "xyz")).max())

    assert err() < 0.0015  # m; measured 1.15 mm on both loops (30 % margin)
    assert err("controller.swing.kp=0", "controller.swing.kd=0") > 0.05  # m; measured 0.18 m: the sole hangs


@loops
def test_eq15_ground_carries_the_swing_reaction(loop):
    """With eq. 15 the ground supplies the swing forces: the horizontal ground force beyond the balance layer's f_u
    grows with the swing sole's measured acceleration (a positive effective mass); without it, it does not.

    f_u = -K_PC (r_C - r_C,des) - K_DC r_C' (eq. 23 on one foot, the reference at rest) from the trace's CoM and
    the config's gains; the swing sole's acceleration is differentiated from its logged position.
    """
    def slope(*ov):
        d = simulate("reach", loop, *ov, duration=REACH_S).trace
        t = d.t.to_numpy()
        m = t >= 2.0
        excess, acc = [], []
        for a in "xy":
            f_u = -100.0 * (d[f"com_{a}"] - d[f"com_{a}_des"]) - 50.0 * d[f"com_v{a}"]  # reach.yaml's kp_xy, kd_xy
            excess.append((d[f"grf_{a}"] - f_u).to_numpy()[m])
            acc.append(np.gradient(np.gradient(d[f"rfoot_{a}"].to_numpy(), t), t)[m])
        excess, acc = np.concatenate(excess), np.concatenate(acc)
        return float(acc @ excess / (acc @ acc))  # kg, least squares through the origin

    assert slope() > 2.0  # kg; measured 3.3 kg on both loops (eq. 15's sign negated: -5.1 kg on 2-4 s)
    assert abs(slope("controller.swing.compensate=false")) < 1.0  # kg; measured -0.08 kg


@loops
def test_swing_moment_compensation_brings_the_measured_zmp_to_the_commanded(loop):
    """The stepping gait (configs/speed_walking_stepping.yaml, unpushed over 1-3 s): with the floating forces' roll and
    pitch moment put into the desired ZMP (``controller.swing.compensate_moment``, a departure, on in that config) the measured centre of
    pressure follows the commanded one closer than with eq. 15's force compensation alone, whose commanded ZMP leaves
    out the moment the swing sole's force pair makes about the CoM (docs/walking.md, "The swing's moment")."""
    def err(on, *ov):
        d = simulate("speed_walking_stepping", loop, f"controller.swing.compensate_moment={on}", *ov, duration=3.0).trace
        m = d.t >= 1.0
        return rms(np.hypot(d.zmp_x - d.zmp_x_cmd, d.zmp_y - d.zmp_y_cmd)[m].dropna())

    on, off = err("true"), err("false")
    assert off > 0.06  # m; measured 7.2 cm on both loops (the shipped attitude gain, 250 N m/rad)
    assert on < 0.9 * off  # measured 5.2 cm, 0.73x (the shift's sign negated: see make mutations)
    # the balance first (the GAF truncated as printed, the moment as far as the sole allows): measured 5.6 cm, 0.78x
    assert err("true", "controller.swing.moment_priority=balance") < 0.93 * off


def _swing_tilt_and_cop_offset(loop, *ov):
    """Over 1-3 s of the unpushed stepping gait: the RMS tilt (rad) of the sole out of contact, and the mean forward
    offset (m) of the measured centre of pressure from the commanded one in single support."""
    d = simulate("speed_walking_stepping", loop, *ov, duration=3.0).trace
    d = d[d.t >= 1.0]
    tilt = []
    for f in ("lfoot", "rfoot"):
        swing = d[f + "_contact"].to_numpy() < 0.5
        tilt.append(np.arccos(np.cos(d[f + "_roll"]) * np.cos(d[f + "_pitch"])).to_numpy()[swing])
    single = d[(d.lfoot_contact > 0.5) ^ (d.rfoot_contact > 0.5)].dropna(subset=["zmp_x", "zmp_x_cmd"])
    return rms(np.concatenate(tilt)), float((single.zmp_x - single.zmp_x_cmd).mean())


@loops
def test_ankle_damping_feedforward_levels_the_swing_sole_and_centres_the_cop(loop):
    """The ankles' passive damper (sim.ankle_damping, 20 N m s/rad in speed_walking_stepping) fed forward at the rates
    that hold each sole still (``controller.damping.ankle_model``, a departure, off in the shipped configs).

    On the swing ankle: the damper no longer drags the sole along with the swinging shank, so the swing sole stays
    level. On the stance ankles too (``ankle_feedforward: all``): the damper no longer moves the centre of pressure
    forward by b |w_shank| / f_z, so the measured one sits on the commanded one (docs/walking.md, "The ankles'
    passive damper")."""
    tilt_off, cop_off = _swing_tilt_and_cop_offset(loop)
    tilt_swing, cop_swing = _swing_tilt_and_cop_offset(loop, "controller.damping.ankle_model=20",
                                                       "controller.damping.ankle_feedforward=swing")
    _, cop_all = _swing_tilt_and_cop_offset(loop, "controller.damping.ankle_model=20",
                                            "controller.damping.ankle_feedforward=all")
    assert tilt_off > 0.07  # rad; measured 0.103 rad (the sole lands 0.17 rad toe up)
    assert tilt_swing < 0.3 * tilt_off  # measured 0.010 rad
    assert cop_swing > 0.015  # m; measured 2.9 cm ahead (1.5 cm without the feed-forward, whose heel-first landings offset it)
    assert abs(cop_all) < 0.3 * cop_swing  # measured 0.19 cm


# --- eqs. 19-21: yaw ---------------------------------------------------------------------------

@loops
def test_eq19_heading_error_decays(loop):
    """Standing turned by 0.1 rad from the heading reference (0): eq. 19 turns the pelvis back."""
    def yaw(on):
        d = stand(loop, f"controller.yaw.heading={str(on).lower()}", duration=0.5, perturb="yaw_offset").trace
        assert d.base_yaw.iloc[0] == pytest.approx(YAW_OFFSET)
        return abs(float(d.base_yaw.iloc[-1]))

    assert yaw(True) < 0.005  # rad at 0.5 s; measured 0.002 rad on both loops (2.5x margin)
    assert yaw(False) > 0.09  # rad; measured 0.102 rad: nothing else turns it


@loops
def test_eq20_swing_compensation_reduces_base_yaw(loop):
    """The reach with eq. 19 off: eq. 20 on leaves at most 0.8x the base yaw of eq. 20 off (issue 19's criterion)."""
    peak = {}
    for on in (True, False):
        d = simulate("reach", loop, "controller.yaw.heading=false", f"controller.yaw.compensate_swing={str(on).lower()}",
                     duration=REACH_S).trace
        peak[on] = float(d.base_yaw.abs().max())
    # measured on 3 s: 0.071 rad on, 0.206 rad off (0.35x); on 10 s 0.12 and 0.21 rad, the printed sign 1.47 rad
    assert peak[True] <= 0.8 * peak[False]


def test_eq21_contact_couple_gives_the_commanded_yaw_moment():
    """B^# tau_z (eq. 21): the simulator's corner forces put the commanded yaw moment on the robot.

    Standing turned by 0.1 rad with eq. 19 on (tau_z = -100 N m at first), the yaw moment of the corner forces
    about their centroid, mean over 10-50 ms, against the mean commanded tau_z; with eq. 19 off no couple is
    commanded and the measured moment is the background of the standing robot.
    """
    moment = {}
    for on in (True, False):
        p = posed("stand_push", "scenario.push_force=0", f"controller.yaw.heading={str(on).lower()}",
                  seconds=0.06, perturb="yaw_offset")
        r = p.points - p.points.mean(axis=1, keepdims=True)
        M_z = (r[..., 0] * p.forces[..., 1] - r[..., 1] * p.forces[..., 0]).sum(axis=1)  # N m, per physics step
        moment[on] = (float(M_z[20:100].mean()), float(np.mean([c.tau_z for c in p.commands[10:50]])))
    measured, commanded = moment[True]
    assert commanded < -30.0  # N m: a couple is asked for (measured -42 N m mean, -100 N m at t = 0)
    assert measured == pytest.approx(commanded, rel=0.25)  # measured -45.6 N m against -42.0 N m (9 %)
    assert abs(moment[False][0]) < 15.0  # N m; measured -9 N m without a command


# --- eq. 22: symmetric walking control -----------------------------------------------------------

def _touchdowns(d):
    """(row before, row at) of each support exchange after the first second (the start-up steps) of a walk."""
    ex = d.index[(d.touchdowns.diff() > 0) & (d.t > 1.0)]
    return [(d.loc[i - 1], d.loc[i]) for i in ex]


def test_eq22_swing_sole_lands_a_stride_ahead():
    """Push walking before its first push (the references are eq. 22's, computed in Python for both loops): each
    swing sole lands ahead of the stance sole by about the switching stride, where eq. 22's mirror put it."""
    d = simulate("push_walking", "compiled", duration=3.8).trace
    steps = _touchdowns(d)
    assert len(steps) >= 9  # measured 11 exchanges over 1-3.8 s
    for before, now in steps:
        new, old = ("lfoot", "rfoot") if now.stance == 0 else ("rfoot", "lfoot")
        ahead = now[f"{new}_x"] - now[f"{old}_x"]
        assert 0.10 < ahead < 0.165  # m; measured 0.114-0.150 m (stride 0.15 m), 1.4 cm margin each side
        miss = np.hypot(before[f"{new}_x"] - before.swing_x_des, before[f"{new}_y"] - before.swing_y_des)
        assert miss < 0.025  # m from the mirror target at touchdown; measured up to 1.9 cm


def test_eq22_swing_sole_clears_the_ground():
    """Eq. 22's third row lifts the swing sole above the ground (not below, as printed): its height peaks each step."""
    d = simulate("push_walking", "compiled", duration=3.8).trace
    ex = list(d.index[d.touchdowns.diff() > 0])
    peaks = []
    for a, b in zip(ex[:-1], ex[1:]):
        seg = d.loc[a:b - 1]
        peaks.append(float(np.where(seg.stance == 0, seg.rfoot_z, seg.lfoot_z).max()))
    assert len(peaks) >= 10
    assert min(peaks) > 0.018  # m; measured 0.024 m (of a 0.08 m clearance at d_xy = 0), 25 % margin
    assert np.mean(peaks) > 0.033  # m; measured 0.041 m


# --- eq. 24 and the pelvis hold ----------------------------------------------------------------

@loops
def test_eq24_torso_follows_its_pitch_reference(loop):
    """The squat's 0.2 rad torso pitch sinusoid: the RMS torso pitch error with eq. 24 against its gains at 0."""
    def err(*ov):
        d = simulate("squat", loop, *ov, duration=SQUAT_S).trace
        e = d[d.t >= 0.5]
        return rms(e.torso_pitch - e.torso_pitch_des)

    assert err() < 0.005  # rad; measured 0.0034 rad on both loops (1.5x margin)
    assert err("controller.attitude.kp=0", "controller.attitude.kd=0") > 0.05  # rad; measured 0.13 rad: the HAT lags and sags


@loops
def test_pelvis_hold_keeps_the_pelvis_level(loop):
    """The squat: the largest pelvis roll or pitch with the pelvis hold against without (controller.pelvis.enabled)."""
    def tilt(*ov):
        d = simulate("squat", loop, *ov, duration=SQUAT_S).trace
        return float(np.abs(np.concatenate(pelvis_roll_pitch(d))).max())

    assert tilt() < 0.01  # rad; measured 0.0046 rad (pitch) on both loops (2x margin)
    assert tilt("controller.pelvis.enabled=false") > 0.1  # rad; measured 0.48 rad: the pelvis pitches with the torso


# --- the contact-force QP (controller.distribution: qp) ----------------------------------------

def test_qp_commands_no_pulling_corners():
    """stand_push's 200 N push (here at 0.3 s): eq. 10's pseudo-inverse then commands pulling corners, the QP never."""
    pulls = {}
    for dist in ("pinv", "qp"):
        d = simulate("stand_push", "compiled", f"controller.distribution={dist}", "scenario.push_start=0.3",
                     duration=0.8).trace
        pulls[dist] = int((d.pull_corners > 0).sum())
    assert pulls["pinv"] > 10  # rows; measured 37 rows from 0.6 s (pulling corners of the recovering CoM)
    assert pulls["qp"] == 0


# --- hopping (configs/hopping.yaml): the energy rule and the flight hold ------------------------

HOP_S = 3.0  # s: the first flight comes at about 0.9 s, then one every 0.45 s


def _hop_flights(d) -> list:
    """Flight phases of >= 30 ms (both contact flags 0) of a hopping trace: (first row, one past the last, s)."""
    from repro.metrics import HOP_FLIGHT_TIME, flight_phases
    return [p for p in flight_phases(d, float(d.t[1] - d.t[0])) if p[2] >= HOP_FLIGHT_TIME]


@loops
def test_hop_energy_rule_keeps_the_robot_hopping(loop):
    """The energy rule's reference velocity (eq. 23's damping term becomes -K_DC s z'): flights of >= 30 ms in 3 s,
    against the plain damped spring (scenario.energy_rule false), whose first fall into it dies out."""
    on = _hop_flights(simulate("hopping", loop, duration=HOP_S).trace)
    off = _hop_flights(simulate("hopping", loop, "scenario.energy_rule=false", duration=HOP_S).trace)
    assert len(on) >= 4  # measured 5 flights on both loops (one of margin)
    assert len(off) == 0  # measured 0: the 9 J of the first fall decays to 1e-8 J by 3 s


@loops
def test_hop_flight_hold_keeps_the_joints_at_take_off(loop):
    """Eq. 12's tau_a in flight: the largest leg-joint excursion from its take-off angle over the flights, the hold
    against no hold (flight gains 0)."""
    def excursion(*ov):
        d = simulate("hopping", loop, *ov, duration=HOP_S).trace
        cols = [c for c in d.columns if c.startswith("q_") and ("hip" in c or "knee" in c)]
        return max(float((d[cols].iloc[a:b] - d[cols].iloc[a]).abs().to_numpy().max()) for a, b, _ in _hop_flights(d))

    held = excursion()
    assert held < 0.02  # rad; measured 0.0138 rad on both loops (1.45x margin)
    assert excursion("scenario.flight_kp=0", "scenario.flight_kd=0", "scenario.flight_ankle_kp=0",
                     "scenario.flight_ankle_kd=0") > 0.08  # rad; measured 0.155 rad (python), 0.157 rad (compiled)

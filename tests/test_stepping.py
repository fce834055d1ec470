"""The stepping layer (repro.control.stepping, issue 20): each term against its switch, on the truncated LIPM.

The layer plans on the linear inverted pendulum whose ZMP is the CoM projection clipped to the
stance sole (the printed balancing with f_xu = 0). These tests step that pendulum with the
layer's own placement (``Stepper.place``) and measure what each term is there to do: the speed a
push gives kept, the lateral drift removed, a model error learnt. Each term off (or its sign
negated, ``repro.mutations``) leaves the quantity clearly worse. The bounds are the values
measured on the correct program with the margins stated beside them.
"""
from pathlib import Path

import numpy as np
import pytest

from repro.scenarios.walking import WalkingScenario
from repro.schema import ContactCfg, SteppingCfg
from repro.control.stepping import Stepper, lift_height, predict, quintic, quintic_eval

HALF = np.array([0.075, 0.05])  # m, half the sole (model I: 0.15 m x 0.10 m)
MASS = 75.0  # kg, model I
CONFIGS = Path(__file__).resolve().parent.parent / "configs"


def stepper(**kw) -> Stepper:
    sc = WalkingScenario(stepping=SteppingCfg(**kw))
    return Stepper(sc.stepping, sc, ContactCfg(), 1000.0, 4)


def walk(st: Stepper, steps: int, v0=(0.5, 0.0), kick=None, drag: float = 0.0, fixed_step=None):
    """Step the truncated LIPM ``steps`` times with the layer's placement at each touchdown.

    ``kick`` (step index, (dvx, dvy)) adds a velocity jump (a push of dv x 75 kg N s) at that
    touchdown; ``drag`` (N) a constant backward force the planner does not know (a model error);
    ``fixed_step`` (m) replaces the placement by a fixed step ahead of the stance sole (the
    layer off). Returns per touchdown: CoM velocity (2,) and |DCM - stance sole centre| (m)."""
    T = st.cfg.step_time
    c, v = np.array([0.0, -0.035]), np.array(v0, dtype=float)
    foot, st.plan.stance = np.array([0.0, 0.035]), "left"
    out_v, out_b = [], []
    for k in range(steps):
        # the step: truncated LIPM on the stance sole, with the unknown drag
        n = 50
        h = T / n
        for _ in range(n):
            a = st.omega ** 2 * (c - np.clip(c, foot - HALF, foot + HALF)) - np.array([drag / MASS, 0.0])
            v = v + h * a
            c = c + h * v
        if kick is not None and k == kick[0]:
            v = v + np.asarray(kick[1])
        out_v.append(v.copy())
        out_b.append(float(np.linalg.norm(c + v / st.omega - foot)))
        # touchdown: the learnt bias, then the new sole where the layer places it
        if fixed_step is None:
            st.learn(c + v / st.omega - foot)
            p, _ = st.place(c, v, foot, HALF, 0.0, None)
            side = 1.0 if st.plan.stance == "right" else -1.0  # the new sole's side
            p, _ = st.clamp(p, foot, side)
        else:
            p = foot + np.array([fixed_step, -0.07 if st.plan.stance == "left" else 0.07])
        foot = p
        st.plan.stance = "right" if st.plan.stance == "left" else "left"
    return np.array(out_v), np.array(out_b)


def test_stepping_placement_keeps_the_speed_a_push_gives():
    """The neutral sagittal rule: after a 150 N s push from the front (-2 m/s on 75 kg) at 0.69 m/s the gait
    walks backwards at a steady speed, the DCM staying within a step of the stance sole."""
    v, b = walk(stepper(), 40, kick=(20, (-2.0, 0.0)))
    assert v[30, 0] < -0.5  # m/s; measured -0.76 m/s
    assert abs(v[39, 0] - v[30, 0]) < 0.02  # m/s over the last 9 steps; measured 0.004 m/s
    assert b.max() < 0.5  # m, |DCM - stance sole centre| at touchdowns; measured 0.32 m


def test_stepping_placement_off_lets_the_capture_point_run_away():
    """The same push with a fixed 0.125 m step (the placement off): the DCM leaves the stance sole for good."""
    _, b = walk(stepper(), 16, kick=(4, (-2.0, 0.0)), fixed_step=0.125)
    assert b[-1] > 3.0  # m; measured 1.7e4 m


def test_stepping_lateral_gain_removes_the_lateral_drift():
    """A sideways 0.3 m/s (a 22 N s push) decays step by step with lateral_gain 0.5; neutral (0), the step-width
    bound turns the drift into a fall."""
    v_on, _ = walk(stepper(lateral_gain=0.5), 24, kick=(3, (0.0, 0.3)))
    v_off, _ = walk(stepper(lateral_gain=0.0), 24, kick=(3, (0.0, 0.3)))
    assert abs(np.mean(v_on[-4:, 1])) < 0.05  # m/s mean lateral speed over the last 4 steps; measured 0.000 m/s
    assert abs(np.mean(v_off[-4:, 1])) > 1.0  # m/s; measured > 1e4 m/s


def test_stepping_bias_learns_a_model_error():
    """A 20 N drag the LIPM does not model: with bias_gain 0.3 the speed settles; without, it keeps falling."""
    v_on, _ = walk(stepper(bias_gain=0.3), 30, drag=20.0)
    v_off, _ = walk(stepper(bias_gain=0.0), 30, drag=20.0)
    assert abs(v_on[29, 0] - v_on[20, 0]) < 0.02  # m/s; measured 0.000 m/s (settled at 0.12 m/s)
    assert v_off[29, 0] < v_off[20, 0] - 0.3  # m/s; measured -0.72 -> -1.30 m/s


def test_stepping_timing_shortens_a_step_beyond_reach():
    """After a push whose landing point lies beyond max_step at the nominal time, the step ends sooner."""
    st = stepper(max_step=0.4, step_time=0.25, min_step_time=0.15)
    c, v = np.array([0.05, -0.035]), np.array([1.8, 0.0])
    foot = np.array([0.0, 0.035])
    p_nom, _ = st.place(c, v, foot, HALF, 0.25, None)
    p_soon, _ = st.place(c, v, foot, HALF, 0.1, None)
    assert np.linalg.norm(p_nom - foot) > 0.4  # m; the nominal step would exceed the reach
    assert np.linalg.norm(p_soon - foot) < np.linalg.norm(p_nom - foot) - 0.1  # m; a sooner step is shorter


def test_stepping_swing_path_ends_at_rest_on_the_landing_point():
    c = quintic([0.0, 0.1], [0.8, -0.2], [3.0, 0.0], [0.4, 0.12], 0.2)
    p, v, a = quintic_eval(c, 0.2)
    assert np.allclose(p, [0.4, 0.12]) and np.allclose(v, 0.0, atol=1e-9) and np.allclose(a, 0.0, atol=1e-8)
    p, v, a = quintic_eval(c, 0.0)
    assert np.allclose(p, [0.0, 0.1]) and np.allclose(v, [0.8, -0.2]) and np.allclose(a, [3.0, 0.0])
    z0, dz0, _ = lift_height(0.0, 0.05, 0.01)
    zm, _, _ = lift_height(0.45, 0.05, 0.01)
    z1, dz1, _ = lift_height(1.0, 0.05, 0.01)
    assert z0 == pytest.approx(0.0) and dz0 == pytest.approx(0.0)
    assert zm == pytest.approx(0.05)  # m, the clearance held mid-step
    assert z1 == pytest.approx(-0.01) and dz1 == pytest.approx(0.0)  # pressed 1 cm into the ground, at rest


def test_predict_coasts_over_the_sole_and_diverges_past_it():
    """The truncated LIPM: over the sole the CoM coasts; past its edge it accelerates away (omega^2 x distance)."""
    omega = np.sqrt(9.81 / 0.74)
    c, v = predict(np.array([0.0]), np.array([0.3]), -0.075, 0.075, omega, 0.2, n=200)
    assert c[0] == pytest.approx(0.06, abs=1e-6) and v[0] == pytest.approx(0.3)
    c, v = predict(np.array([0.1]), np.array([0.0]), -0.075, 0.075, omega, 0.2, n=2000)
    expected = 0.075 + 0.025 * np.cosh(omega * 0.2)
    assert c[0] == pytest.approx(expected, rel=1e-3)


# --- on the robot (compiled loop; the layer is Python for both loops) ------------------------------
STEPPING = ("scenario.pushes=[]", "scenario.clearance=0.05",
            "scenario.stepping={width: 0.10, step_width: [0.10, 0.40], lateral_gain: 0.8, speed_memory: 0.2, "
            "speed_gain: 0.5, bias_gain: 0.2, touchdown_phase: 0.85, max_swing_force: 200.0}")  # study push_phase_stepping


def test_stepping_swing_force_bound_limits_the_swing_force():
    """The swing target kept within 200 N / (4 K_PF) of the sole: after Fig. 11's first push (1500 N from the front at
    4 s) moves the landing point by tenths of a metre, the swing force (eq. 14, whose reaction eq. 15 puts on the
    stance leg) peaks lower than with the target unbounded."""
    from term_runs import simulate

    push = "scenario.pushes=[{start: 4.0, duration: 0.1, force: [-1500.0, 0.0, 0.0]}]"

    def peak(*extra):
        d = simulate("push_walking", "compiled", *STEPPING, push, *extra, duration=4.4).trace
        d = d[d.t >= 4.0]
        return float(np.nanmax(np.linalg.norm(d[["swing_fx", "swing_fy", "swing_fz"]].to_numpy(), axis=1)))

    bounded, free = peak(), peak("scenario.stepping.max_swing_force=null")
    assert bounded < 0.8 * free  # N, over 4.0-4.4 s; measured 1440 N against 2314 N (the damping term is not bounded)


# --- balance: dcm (the ZMP from the DCM tracking law), on the LIPM with that ZMP -----------------------
INSET = 0.02  # m, SteppingCfg.zmp_inset's default


def dcm_stepper(**kw) -> Stepper:
    return stepper(balance="dcm", **kw)


def walk_dcm(st: Stepper, steps: int, v0=(0.5, 0.0), kick=None, drag: float = 0.0, speed_ref=None, t_late: float = 0.0):
    """Step the LIPM whose ZMP is the layer's tracking law (clipped to the sole shrunk by INSET) ``steps`` times.

    As on the robot, the layer places the new sole at freeze_phase of the planned step (``place_dcm`` on its
    prediction of the rest of the step, ``clamp``); at the touchdown it learns its start-offset bias
    (``learn_start``) and starts the new step's DCM reference. ``kick`` (step, (dvx, dvy)) a velocity jump at a
    touchdown; ``drag`` (N) a backward force the layer does not know; ``t_late`` (s) each step lasts this much
    longer than planned (a late touchdown the plan does not know). Returns per touchdown: CoM velocity (2,),
    |DCM offset from the new sole - the planned one| (m) and the mean |ZMP - sole centre| over the step (m)."""
    T = st.cfg.step_time
    t_place = st.cfg.freeze_phase * T
    omega = st.omega
    c, v = np.array([0.0, -0.035]), np.array(v0, dtype=float)
    foot, st.plan.stance = np.array([0.0, 0.035]), "left"
    st.plan.b_start, st.plan.t_ref = c + v / omega - foot, 0.0
    t = 0.0
    out_v, out_e, out_z = [], [], []

    def run(c, v, t, dur, zs):
        n = max(int(round(dur / 0.002)), 1)
        h = dur / n
        for _ in range(n):
            z = np.clip(st.zmp_law(c + v / omega, st.xi_ref(foot, t), foot), foot - HALF + INSET, foot + HALF - INSET)
            zs.append(float(np.linalg.norm(z - foot)))
            v = v + h * (omega ** 2 * (c - z) - np.array([drag / MASS, 0.0]))
            c = c + h * v
            t += h
        return c, v, t

    for k in range(steps):
        zs = []
        c, v, t = run(c, v, t, t_place, zs)
        p, _, b0 = st.place_dcm(c + v / omega, foot, foot - HALF + INSET, foot + HALF - INSET, t, T - t_place,
                                speed_ref)
        side = 1.0 if st.plan.stance == "right" else -1.0  # the new sole's side
        p, _ = st.clamp(p, foot, side)
        st.plan.b0 = b0
        c, v, t = run(c, v, t, T - t_place + t_late, zs)
        if kick is not None and k == kick[0]:
            v = v + np.asarray(kick[1])
        xi = c + v / omega
        st.learn_start(xi - p)
        st.note_step(t, float(c[0]))
        out_v.append(v.copy())
        out_e.append(float(np.linalg.norm(xi - p - b0)))
        out_z.append(float(np.mean(zs)))
        foot = p
        st.plan.b_start, st.plan.t_ref = b0.copy(), t
        st.plan.stance = "right" if st.plan.stance == "left" else "left"
    return np.array(out_v), np.array(out_e), np.array(out_z)


def test_stepping_dcm_law_tracks_the_reference():
    """Within a step the tracking law removes a DCM error (the ZMP moves towards it, inside the sole): a 3 cm error at
    the step's start decays as e^(-k t) to 1.1 cm at its end (k = 4 1/s, 0.25 s); with the ZMP held at the sole
    centre (the law off) it grows by e^(omega T) instead."""
    def end_error(st):
        foot = np.array([0.0, 0.0])
        st.plan.b_start, st.plan.t_ref = np.array([0.10, 0.0]), 0.0
        xi = foot + st.plan.b_start + np.array([0.03, 0.0])  # 3 cm ahead of the reference
        T, n = st.cfg.step_time, 200
        h = T / n
        for k in range(n):
            z = np.clip(st.zmp_law(xi, st.xi_ref(foot, k * h), foot), foot - HALF + INSET, foot + HALF - INSET)
            xi = xi + h * st.omega * (xi - z)
        return float(np.linalg.norm(xi - st.xi_ref(foot, T)))

    on = end_error(dcm_stepper(dcm_gain=4.0))
    st_off = dcm_stepper()
    st_off.zmp_law = lambda xi, xi_ref, p: p  # the law off: the ZMP at the sole centre
    off = end_error(st_off)
    assert on < 0.015  # m, half the initial error; measured 0.011 m
    assert off > 0.06  # m; measured 0.075 m (0.03 e^(omega 0.25))


def test_stepping_dcm_speed_gain_walks_the_reference():
    """With the speed reference 1 m/s and speed_gain 1 the gait walks 1 m/s; neutral (speed_gain 0) it keeps the
    speed its first step gives (0.8 m/s from the 0.5 m/s start)."""
    v_on, _, _ = walk_dcm(dcm_stepper(speed_gain=1.0), 30, speed_ref=1.0)
    v_off, _, _ = walk_dcm(dcm_stepper(speed_gain=0.0), 30, speed_ref=1.0)
    assert abs(np.mean(v_on[-6:, 0]) - 1.0) < 0.1  # m/s, touchdown speeds over the last 6 steps; measured 1.06 m/s
    assert abs(np.mean(v_off[-6:, 0]) - 1.0) > 0.15  # m/s; measured 0.82 m/s


def test_stepping_dcm_placement_keeps_walking_after_a_push():
    """The placement on the tracking law's LIPM: after a 150 N s push from the front the gait walks on backwards at
    a steady speed with the DCM where the plan puts it; with the lateral gain the lateral speed a 0.3 m/s side push
    gives is removed (neutral, it is kept)."""
    v, e, _ = walk_dcm(dcm_stepper(max_step=0.6), 40, kick=(10, (-2.0, 0.0)))
    assert v[-1, 0] < -1.0 and abs(v[-1, 0] - v[-10, 0]) < 0.1  # m/s; measured -2.32, 0.05 m/s change over 9 steps
    assert e[-10:].max() < 0.01  # m, start-offset error over the last 10 steps; measured 0.002 m
    v_on, _, _ = walk_dcm(dcm_stepper(lateral_gain=0.8), 24, kick=(3, (0.0, 0.3)))
    v_off, _, _ = walk_dcm(dcm_stepper(lateral_gain=0.0, step_width=[0.0, 0.45]), 24, kick=(3, (0.0, 0.3)))
    assert abs(np.mean(v_on[-4:, 1])) < 0.02  # m/s mean lateral speed over the last 4 steps; measured 0.000 m/s
    assert abs(np.mean(v_off[-4:, 1])) > 0.1  # m/s; measured 0.21 m/s


def test_stepping_outward_deadbeat_removes_a_drift_the_width_band_keeps_from_the_next_step():
    """push_walking_stepping's lateral band: soles 0.10 m apart and no nearer (step_width's lower bound = width). With
    lateral_gain 0.5 a step removes half of the DCM's lateral deviation; when the rest points to the side the sole
    just placed is on, the next step, on the other side, may not land inside the band to take it, and over that
    step's stance it grows by e^{omega T} (3.1): on the LIPM a 0.2 m/s sideways kick towards the swing side runs away.
    With outward_deadbeat the step removes such a deviation whole, and the gait is back on its steady lateral sway
    (0.097 m/s at touchdown) within a few steps, kicked or not."""
    def band(**kw) -> Stepper:  # push_walking_stepping's CoM height and lateral band
        sc = WalkingScenario(com_height=0.6909, stepping=SteppingCfg(
            balance="dcm", dcm_gain=2.0, step_time=0.3, max_step=0.55, width=0.10, step_width=[0.10, 0.55],
            lateral_gain=0.5, **kw))
        return Stepper(sc.stepping, sc, ContactCfg(), 1000.0, 4)

    v_off, _, _ = walk_dcm(band(), 24, kick=(3, (0.0, -0.2)))
    v_on, _, _ = walk_dcm(band(outward_deadbeat=True), 24, kick=(3, (0.0, -0.2)))
    steady, _, _ = walk_dcm(band(outward_deadbeat=True), 24)
    sway = np.abs(steady[-4:, 1]).mean()
    assert abs(sway - 0.097) < 0.005  # m/s, the steady gait's lateral speed at touchdown; measured 0.097 m/s
    assert abs(np.abs(v_on[-4:, 1]).mean() - sway) < 0.005  # m/s; measured 0.097 m/s
    assert np.abs(v_off[-4:, 1]).mean() > 1.0  # m/s; measured 3.0e6 m/s (the LIPM has no fall)


def test_stepping_speed_rate_bounds_the_re_acceleration_after_a_push():
    """speed_rate (m/s^2): at 1 m/s with speed_gain 1, a push from the front takes 2 m/s at a touchdown. Unlimited,
    the placement puts the gait back on the reference's steady offset at once: the touchdown speed jumps by 1.1 m/s
    in one step. With speed_rate 1 m/s^2 (0.25 m/s a 0.25 s step) no step changes it by more than 0.3 m/s, and the
    gait still walks the reference's speed again by the end (1.064 m/s, as unlimited)."""
    def run(rate):
        v, _, _ = walk_dcm(dcm_stepper(speed_gain=1.0, max_step=0.6, speed_rate=rate), 50, v0=(1.0, 0.0),
                           kick=(10, (-2.0, 0.0)), speed_ref=1.0)
        return np.diff(v[11:, 0]), v[-1, 0]
    jumps_on, end_on = run(1.0)
    jumps_off, end_off = run(None)
    assert np.abs(jumps_on).max() < 0.3  # m/s per step; measured 0.27
    assert np.abs(jumps_off).max() > 0.8  # m/s; measured 1.12
    assert abs(end_on - end_off) < 0.02 and abs(end_on - 1.0) < 0.1  # m/s; measured 1.064 both


def test_stepping_max_kept_speed_bounds_the_speed_a_push_leaves_the_memory():
    """max_kept_speed (m/s): with speed_memory 1.0 and speed_gain 1 the gait keeps the speed a push gives it, +1.16 m/s
    after a +0.8 m/s kick at 0.6 m/s and -1.16 m/s after a -1.6 m/s one (touchdown speeds over the last 6 of 40
    steps). Held within +-1.0 m/s, the placement walks it back to the bound's speed in either direction, and the
    unpushed gait (0.58 m/s, inside the bound) is the same."""
    def end_speed(cap, kick):
        st = dcm_stepper(speed_gain=1.0, speed_memory=1.0, max_step=0.6, max_kept_speed=cap)
        st.plan.v_given = 0.5  # m/s, as the robot's first step sets it (the start's speed)
        v, _, _ = walk_dcm(st, 40, kick=None if kick is None else (10, (kick, 0.0)))
        return float(np.mean(v[-6:, 0]))
    for kick, sign in ((0.8, 1.0), (-1.6, -1.0)):
        free, bounded = end_speed(None, kick), end_speed(1.0, kick)
        assert sign * free > 1.1  # m/s; measured 1.164 and -1.165
        assert abs(bounded - sign * 1.0) < 0.06  # m/s; measured 0.992 and -1.037
    assert end_speed(1.0, None) == end_speed(None, None)  # the unpushed gait, bit for bit


def test_stepping_speed_loop_walks_the_reference_against_an_unknown_drag():
    """speed_integral (the speed loop): with a 60 N drag the layer does not know, forwards and backwards, the gait asked
    for 1 m/s keeps the touchdown speed the undragged gait has (1.064 m/s, the steady LIPM orbit's, whose mean is the
    reference); the loop off, the drag costs 0.2 m/s."""
    for ref in (1.0, -1.0):
        def run(k, drag):
            v, _, _ = walk_dcm(dcm_stepper(speed_gain=1.0, speed_integral=k, max_step=0.6), 40, v0=(0.5 * ref, 0.0),
                               speed_ref=ref, drag=drag * ref)
            return float(np.mean(v[-6:, 0]))  # m/s, touchdown speed over the last 6 steps
        free = run(0.0, 0.0)
        assert abs(run(0.2, 60.0) - free) < 0.01  # m/s; measured 1.068 against 1.064 (and -1.068, -1.064)
        assert abs(run(0.0, 60.0) - free) > 0.15  # m/s; measured 0.867 (and -0.867)


def test_stepping_speed_loop_on_the_robot_walks_backwards_at_the_reference():
    """speed_integral 0.2 on the robot (speed_walking_stepping unpushed, asked for -1 m/s, 8 s): the gait walks the last
    2 s at the reference; without the loop the speed rate bound and the gait's shortfall from the LIPM's speed (it walks
    0.56-0.83 of what its placement aims at) settle it at a third of it."""
    from term_runs import simulate

    def speed(*extra):
        r = simulate("speed_walking_stepping", "compiled", "scenario.pushes=[]", "scenario.speed=-1.0", *extra,
                     duration=8.0)
        w = r.trace[r.trace.t >= 6.0]
        return r.status, float((w.com_x.iloc[-1] - w.com_x.iloc[0]) / (w.t.iloc[-1] - w.t.iloc[0]))

    status, v_on = speed("scenario.stepping.speed_integral=0.2")
    assert status == "ok" and abs(v_on + 1.0) < 0.1  # m/s; measured -0.992 m/s
    status, v_off = speed()
    assert status == "ok" and v_off > -0.6  # m/s; measured -0.364 m/s


def test_stepping_speed_memory_keeps_push1s_direction_and_takes_push2():
    """speed_memory 1.0 (push_walking_stepping as shipped but for unfreeze_distance, off, and the pelvis hold's damping,
    100 N m s/rad: the gait it was measured on;
    Fig. 11's first two pushes, 8.2 s): the kept speed is each
    step's, so the gait is still walking backwards when push 2 (1500 N from behind at 7.0 s) comes (measured -0.26 m/s
    over 6-7 s) and walks on 1 s past it; at 0.1 the kept speed has turned forward by then (measured +0.26 m/s), push 2
    takes the gait to 2.4 m/s (1.7 m/s at 1.0) and it falls (measured at 7.72 s)."""
    from term_runs import FIG11_BEFORE_PELVIS_DAMPING, simulate

    def run(memory):
        r = simulate("push_walking_stepping", "compiled", f"scenario.stepping.speed_memory={memory}",
                     "scenario.stepping.unfreeze_distance=0", *FIG11_BEFORE_PELVIS_DAMPING, duration=8.2)
        d = r.trace
        return r.status, float(d.com_vx[(d.t >= 6.0) & (d.t < 7.0)].mean())

    (status, v_kept), (status_low, v_low) = run(1.0), run(0.1)
    assert status == "ok" and v_kept < -0.1  # m/s: still walking in push 1's direction
    assert status_low == "fell" and v_low > 0.1


def test_stepping_unfreeze_replans_a_landing_frozen_before_a_push():
    """unfreeze_distance 0.2 m (push_walking_stepping with the pelvis hold's damping at 100 N m s/rad, the gait it was
    measured on; Fig. 11's first push at 4.1225 s, 0.6 of a step in, where the
    landing point freezes): frozen ahead of the stance sole while the push drives the CoM backwards, the landing point
    ends out of the swing leg's reach, the swing knee straightens, the sole never lands (no touchdown in the 0.58 s
    after the push, measured) and the robot falls (at 4.71 s); re-planned once the placement's point moves 0.2 m, the
    swing sole lands 0.18 s after the push's start, 0.34 m behind the CoM (measured), and the run goes on. Before the
    push the freeze holds as before: the two runs are the same to the bit (never freezing would change them)."""
    from term_runs import FIG11_BEFORE_PELVIS_DAMPING, simulate
    shifted = [f"scenario.pushes.{i}.start={t0 + 0.1225:.4f}" for i, t0 in enumerate((4.0, 7.0, 10.0, 13.0, 16.0))]

    def run(distance):
        r = simulate("push_walking_stepping", "compiled", *shifted, f"scenario.stepping.unfreeze_distance={distance}",
                     *FIG11_BEFORE_PELVIS_DAMPING, duration=5.3)
        d = r.trace[r.trace.t >= 4.1225]
        landed = d.t[d.touchdowns.diff() > 0]
        return r.status, (float(landed.iloc[0]) - 4.1225) if len(landed) else np.inf, r.trace[r.trace.t < 4.1225]

    (status_on, first_on, before_on), (status_off, first_off, before_off) = run(0.2), run(0.0)
    assert status_on == "ok" and first_on < 0.3  # s
    assert status_off == "fell" and first_off > 0.5
    assert before_on[["com_x", "com_y", "swing_x_des", "swing_y_des"]].equals(
        before_off[["com_x", "com_y", "swing_x_des", "swing_y_des"]])


def test_stepping_dcm_bias_learns_a_late_touchdown():
    """Each step lasting 30 ms longer than planned (an error the plan does not know): with bias_gain 0.3 the DCM offset
    from the new sole stays within 2 cm of the planned one; without, the gait runs away."""
    _, e_on, _ = walk_dcm(dcm_stepper(bias_gain=0.3, max_bias=0.2), 30, t_late=0.03)
    _, e_off, _ = walk_dcm(dcm_stepper(bias_gain=0.0), 30, t_late=0.03)
    assert e_on[-5:].max() < 0.02  # m; measured 0.015 m
    assert e_off[-5:].min() > 1.0  # m; measured > 4e4 m


def test_stepping_pd_bound_limits_the_horizontal_swing_force():
    """swing_bound: pd_xy: eq. 14's horizontal force, stiffness and damping together, at most max_swing_force, in its
    direction; the bound off, the same errors ask for 520 N."""
    from repro.control.stepping import bound_pd_xy

    kp, kd = 4000.0, 200.0  # N/m, N s/m: eq. 14's gains summed over the four corners
    sole, sole_v = np.array([0.0, 0.0, 0.02]), np.array([0.5, 0.0, 0.0])
    target, vel = np.array([0.1, 0.03, 0.05]), np.array([1.5, 0.2, 0.0])

    def force(tg, vl):
        return kp * (tg[:2] - sole[:2]) + kd * (vl[:2] - sole_v[:2])

    f_free = force(target, vel)
    tg, vl = bound_pd_xy(target, vel, sole, sole_v, 200.0, kp, kd)
    f = force(tg, vl)
    assert np.linalg.norm(f_free) > 400.0  # N; 601 N
    assert np.linalg.norm(f) == pytest.approx(200.0)  # N
    assert np.allclose(f / np.linalg.norm(f), f_free / np.linalg.norm(f_free))  # the same direction
    assert tg[2] == target[2]  # the vertical untouched


def test_stepping_dcm_balance_on_the_robot_follows_the_speed_reference():
    """balance: dcm on the robot (speed_walking_stepping unpushed, 3 s, the reference ramping 0.5 -> 1 m/s): the GAF
    M omega^2 (r_C - ZMP) of the tracking law walks the last second faster, nearer the reference, than the printed
    balancing under the same stepping layer (whose steps alone aim at the reference's DCM offsets). Measured with the
    swing's moment compensation off, the swing-sole attitude gain at 50 N m/rad and the bias bound at 0.2 m, the config
    before they were shipped."""
    from term_runs import simulate

    def last_second_speed(*extra):
        r = simulate("speed_walking_stepping", "compiled", "scenario.pushes=[]", "controller.swing.compensate_moment=false",
                     "controller.swing.attitude_kp=50", "scenario.stepping.max_bias=0.2", *extra, duration=3.0)
        d = r.trace
        w = d[d.t >= 2.0]
        return r.status, float((w.com_x.iloc[-1] - w.com_x.iloc[0]) / (w.t.iloc[-1] - w.t.iloc[0]))

    status, v_on = last_second_speed()
    _, v_printed = last_second_speed("scenario.stepping.balance=printed")
    assert status == "ok"
    assert v_on > v_printed + 0.08  # m/s; measured 0.77 against 0.61 m/s


def test_stepping_fast_gait_is_taken_above_its_speed_only():
    """fast_above: a run asked for more than it steps with fast_step_time and fast_max_swing_force; at or below it, or
    without it, the config is the same object."""
    from repro.schema import SteppingCfg
    cfg = SteppingCfg(step_time=0.3, max_swing_force=200.0, fast_above=1.0, fast_step_time=0.25, fast_max_swing_force=350.0)
    fast = cfg.for_speed(1.3)
    assert (fast.step_time, fast.max_swing_force) == (0.25, 350.0)
    assert cfg.for_speed(1.0) is cfg and cfg.for_speed(0.7) is cfg and cfg.for_speed(None) is cfg
    assert SteppingCfg(step_time=0.3).for_speed(1.3).step_time == 0.3  # off by default
    assert fast.speed_rate is None  # fast_speed_rate null: speed_rate's
    rated = SteppingCfg(speed_rate=0.5, fast_above=1.0, fast_speed_rate=2.0)
    assert rated.for_speed(1.3).speed_rate == 2.0 and rated.for_speed(1.0).speed_rate == 0.5


def test_stepping_fast_gait_walks_a_fast_reference():
    """speed_walking_stepping asked for 1.3 m/s, unpushed, 8 s: with its fast gait (0.25 s steps, a 350 N swing bound
    above 1 m/s) it walks the 8 s at about the reference; with the 1 m/s gait it falls before 6 s."""
    from term_runs import simulate

    def run(fast_above):
        r = simulate("speed_walking_stepping", "compiled", "scenario.pushes=[]", "scenario.speed=1.3",
                     f"scenario.stepping.fast_above={fast_above}", duration=8.0)
        d = r.trace
        w = d[d.t >= d.t.iloc[-1] - 1.0]
        return r.status, float(d.t.iloc[-1]), float((w.com_x.iloc[-1] - w.com_x.iloc[0]) / (w.t.iloc[-1] - w.t.iloc[0]))

    status, _, v = run("1.0")
    assert status == "ok" and abs(v - 1.3) < 0.1  # m/s; measured 1.311 m/s over 7-8 s
    status, t_end, _ = run("null")
    assert status == "fell" and t_end < 6.5  # s; measured a fall at 5.785 s


def test_stepping_torso_counter_keeps_the_swing_reaction_off_the_stance_sole():
    """torso_counter: 1 (push_walking_stepping unpushed, 3 s): the HAT counter-rotating against the swing force's moment
    about the CoM, the measured ZMP moves less per N of forward swing force (its distance from the ZMP of the
    commanded contact forces, regressed on the swing force over single support) than with the counter-rotation off."""
    from term_runs import FIG11_BEFORE_SPEED_KEEPING as BEFORE, simulate

    def slope(*extra):
        r = simulate("push_walking_stepping", "compiled", *BEFORE, "scenario.pushes=[]", *extra, duration=3.0)
        d = r.trace
        d = d[(d.t > 0.5) & ((d.lfoot_contact > 0.5) != (d.rfoot_contact > 0.5))]
        d = d[np.isfinite(d.zmp_x) & np.isfinite(d.zmp_x_cmd) & np.isfinite(d.swing_fx)]
        A = np.c_[d.swing_fx, np.ones(len(d))]
        return r.status, float(np.linalg.lstsq(A, (d.zmp_x - d.zmp_x_cmd).to_numpy(), rcond=None)[0][0])

    (status, on), (_, off) = slope(), slope("scenario.stepping.torso_counter=0")
    assert status == "ok"  # the counter-rotation the other way round falls at 1.27 s
    assert abs(on) < 0.5 * abs(off)  # m/N; measured -0.07 against 0.51 mm/N


def test_stepping_torso_counter_limit_bounds_the_torso_reference():
    """torso_counter_limit (N m; push_walking_stepping unpushed, 2 s, the pelvis hold's damping at 100 N m s/rad as
    measured): the counter moment shifts eq. 24's reference by
    at most limit / K_PA per axis. Unbounded the pitch reference reaches 0.098 rad; at 50 N m (K_PA 1000) it stays
    within 0.05 rad and still follows the swing force's moment both ways (forward and backward leans)."""
    from term_runs import FIG11_BEFORE_PELVIS_DAMPING, simulate

    def refs(*extra):
        r = simulate("push_walking_stepping", "compiled", "scenario.pushes=[]", *FIG11_BEFORE_PELVIS_DAMPING, *extra,
                     duration=2.0)
        return r.status, r.trace.torso_pitch_des.to_numpy(), r.trace.torso_roll_des.to_numpy()

    _, free, _ = refs()
    status, pitch, roll = refs("scenario.stepping.torso_counter_limit=50.0")
    assert status == "ok"
    assert np.nanmax(np.abs(free)) > 0.09  # rad; measured 0.0975
    assert max(np.nanmax(np.abs(pitch)), np.nanmax(np.abs(roll))) <= 0.05 + 1e-12  # rad; measured 0.05 and 0.027
    assert (pitch > 1e-4).mean() > 0.2 and (pitch < -1e-4).mean() > 0.2  # of the rows; measured 0.64 and 0.34


def test_stepping_landing_hold_keeps_a_lagging_swing_sole_up():
    """landing_hold 0.1 m (push_walking_stepping with the pelvis hold's damping at 100 N m s/rad, as measured; one
    1500 N push from behind at 3.1 or 3.2 s): the sole that its force bound holds back after the push is kept at its
    clearance while it lags its path, so it touches down near its path's point; off, the clearance's clock brings it
    down short of it. Measured at the first touchdown after the push, the sole's horizontal distance from the swing
    target on the row before it."""
    from term_runs import FIG11_BEFORE_PELVIS_DAMPING, simulate

    def first_lag(start, hold):
        push = f"scenario.pushes=[{{start: {start}, duration: 0.1, force: [1500.0, 0.0, 0.0]}}]"
        d = simulate("push_walking_stepping", "compiled", push, f"scenario.stepping.landing_hold={hold}",
                     *FIG11_BEFORE_PELVIS_DAMPING, duration=start + 0.6).trace
        i = next(i for i in np.flatnonzero(d.touchdowns.diff().fillna(0).to_numpy() > 0) if d.t.iloc[i] >= start)
        prev = d.iloc[i - 1]
        side = "l" if prev.stance == 1 else "r"  # stance 1: the right sole; the left one swings
        return float(np.hypot(prev.swing_x_des - prev[f"{side}foot_x"], prev.swing_y_des - prev[f"{side}foot_y"]))

    for start in (3.1, 3.2):
        held, free = first_lag(start, 0.1), first_lag(start, 0.0)
        assert held < 0.1 < free  # m; measured 0.018 against 0.288 (3.1 s) and 0.033 against 0.104 (3.2 s)


def test_stepping_inner_margin_ends_a_crossing_step_sooner():
    """inner_margin 0.05 m (push_walking_stepping; one 1000 N push towards -y at 3.09 or 3.15 s, the right sole in
    stance): the push drives the DCM over the stance sole, the placement asks the left sole to cross it, and the step
    ends sooner, so the right sole can step out sooner: the first touchdown after the push comes at 0.15 and 0.09 s
    against 0.275 and 0.20 s off (measured). Unpushed no step asks for that, and 4 s of the gait are the same bits."""
    from term_runs import FIG11_BEFORE_OUTWARD, simulate

    def first_touchdown(start, margin):
        push = f"scenario.pushes=[{{start: {start}, duration: 0.1, force: [0.0, -1000.0, 0.0]}}]"
        d = simulate("push_walking_stepping", "compiled", *FIG11_BEFORE_OUTWARD, push,
                     f"scenario.stepping.inner_margin={margin}", duration=start + 0.5).trace
        return float(d.t[(d.touchdowns.diff() > 0) & (d.t >= start)].iloc[0]) - start

    for start in (3.09, 3.15):
        assert first_touchdown(start, "0.05") < first_touchdown(start, "null") - 0.08  # s
    quiet = [simulate("push_walking_stepping", "compiled", *FIG11_BEFORE_OUTWARD, "scenario.pushes=[]",
                      f"scenario.stepping.inner_margin={m}", duration=4.0).trace for m in ("0.05", "null")]
    assert quiet[0].equals(quiet[1])


def test_trunk_com_leaves_the_legs_motion_out():
    """com_estimate: trunk (``TrunkCom``): on model I standing still the estimate is the CoM; a leg swung (its hip and
    knee moved, its hip still turning, the trunk at rest) moves and speeds the CoM, while the estimate moves by only the
    low-pass's share dt / tau of it. The legs' bodies are those below the pelvis."""
    from repro.config import load_config
    from repro.control.stepping import TrunkCom
    from repro.model.pose import stand
    from repro.model.robot import N_BASE, load_robot

    cfg = load_config(CONFIGS / "speed_walking_stepping.yaml")
    robot = load_robot(cfg.model)
    stand(robot, cfg.initial.knee, feet_y=cfg.initial.feet_y, feet_x=tuple(cfg.initial.feet_x))
    est = TrunkCom(robot, 0.5)
    assert sorted(b.getName() for b in est.bodies) == ["hat", "pelvis", "torso_roll_link", "torso_yaw_link"]
    assert abs(est.mass - 46.6) < 1e-9  # kg, of model I's 75
    c0, v0 = robot.com().copy(), robot.com_velocity().copy()
    c, v = est.update(0.0, c0, v0)
    assert np.array_equal(c, c0) and np.array_equal(v, v0)  # the offset starts at the CoM's

    skel = robot.skel
    hip, knee = (N_BASE + robot.joint_index(j) for j in ("left_hip_pitch", "left_knee_pitch"))
    skel.setPosition(hip, skel.getPosition(hip) - 0.8)  # rad: the left leg swung forward
    skel.setPosition(knee, skel.getPosition(knee) + 0.3)
    skel.setVelocity(hip, -6.0)  # rad/s, still swinging
    c1, v1 = robot.com().copy(), robot.com_velocity().copy()
    moved, speed = np.hypot(*(c1 - c0)[:2]), np.hypot(*v1[:2])
    assert moved > 0.02 and speed > 0.1  # m, m/s: the CoM moves with the leg (measured 0.030 m, 0.175 m/s)
    dt = 0.001
    c, v = est.update(dt, c1, v1)
    assert np.hypot(*(c - c0)[:2]) < 2 * dt / 0.5 * moved  # the estimate moves by dt / tau of it
    assert np.hypot(*v[:2]) < 2 * dt / 0.5 * speed
    assert c[2] == c1[2] and v[2] == v1[2]  # the height and its rate stay the CoM's


def test_stepping_trunk_com_keeps_the_stance_soles_flatter():
    """com_estimate: trunk on the robot (speed_walking_stepping unpushed at 0.85 m/s, 4 s): the DCM law no longer answers
    the swing leg's surge by moving the ZMP toward the toe and back, and the stance soles lie flat (tilt < 0.1 rad) for
    more of their contact time than with the CoM."""
    from repro.metrics import flat_sole_share
    from term_runs import simulate

    def flat(est):
        r = simulate("speed_walking_stepping", "compiled", "scenario.pushes=[]", "scenario.speed=0.85",
                     f"scenario.stepping.com_estimate={est}", duration=4.0)
        return r.status, flat_sole_share(r.trace)[0]

    (status, on), (status_off, off) = flat("trunk"), flat("com")
    assert status == "ok" and status_off == "ok"
    assert on > off + 3.5  # %; measured 94.5 against 87.6


def test_outward_deadbeat_without_the_dcm_placement_is_refused():
    """outward_deadbeat acts in the DCM placement's lateral rule only; with the printed balancing it would do nothing,
    so load_config refuses the config, naming the file and the field."""
    from repro.config import load_config
    from repro.errors import ConfigError
    from repro.run import REPO_ROOT
    path = REPO_ROOT / "configs" / "push_walking_stepping.yaml"
    with pytest.raises(ConfigError, match=rf"^{path}: scenario\.stepping\.outward_deadbeat = True: needs balance = dcm"):
        load_config(path, ["scenario.stepping.outward_deadbeat=true", "scenario.stepping.balance=printed",
                           "controller.com.feedforward=false"])
    assert load_config(path, ["scenario.stepping.outward_deadbeat=true"]).scenario.stepping.outward_deadbeat


@pytest.mark.parametrize("field, value, other", [
    ("landing_hold", "0.1", "scenario.stepping.swing_bound=stiffness"),  # the hold reads the sole pd_xy reads
    ("inner_margin", "0.05", "scenario.stepping.path=linear"),  # the DCM placement's timing, in the quintic tick
    ("max_kept_speed", "1.0", "scenario.stepping.speed_memory=0"),  # nothing kept to bound
    ("torso_counter_limit", "50.0", "scenario.stepping.torso_counter=0"),  # no counter moment to bound
])
def test_a_stepping_departure_that_would_do_nothing_is_refused(field, value, other):
    """Each of these departures acts on one path of the layer only; asked for where it would do nothing, load_config
    refuses the config, naming the file and the field, instead of running it silently unchanged. On the shipped
    config's own path each loads."""
    from repro.config import load_config
    from repro.errors import ConfigError
    from repro.run import REPO_ROOT
    path = REPO_ROOT / "configs" / "push_walking_stepping.yaml"
    with pytest.raises(ConfigError, match=rf"^{path}: scenario\.stepping\.{field} = "):
        load_config(path, [f"scenario.stepping.{field}={value}", other])
    assert getattr(load_config(path, [f"scenario.stepping.{field}={value}"]).scenario.stepping, field) == float(value)


def test_dcm_balance_without_feedforward_is_refused_naming_the_file_and_field():
    """balance: dcm puts its horizontal GAF in as M r_C,des'' (controller.com.feedforward); without it the layer's
    ZMP law would be silently dropped, so load_config refuses the config, naming the file and the field."""
    from repro.config import load_config
    from repro.errors import ConfigError
    from repro.run import REPO_ROOT
    path = REPO_ROOT / "configs" / "speed_walking_stepping.yaml"
    with pytest.raises(ConfigError, match=rf"^{path}: controller\.com\.feedforward = False: "):
        load_config(path, ["controller.com.feedforward=false"])
    assert load_config(path).controller.com.feedforward  # the shipped config has it on


def test_dcm_prediction_on_floats_gives_the_array_formulation_bit_for_bit():
    """``Stepper.predict_dcm`` runs its Euler steps on Python floats for speed; its numbers are those of the law
    written on arrays here (xi_ref, the law, ``np.clip``, xi + h omega (xi - z)) bit for bit, on 2000 random
    states, ZMPs clipped on either side and NaN included."""
    rng = np.random.default_rng(20)
    st = dcm_stepper(dcm_gain=4.0)
    for i in range(2000):
        st.plan.b_start, st.plan.t_ref = rng.normal(0.0, 0.15, 2), float(rng.uniform(0.0, 5.0))
        foot = rng.normal(0.0, 0.5, 2)
        lo, hi = foot - HALF + INSET, foot + HALF - INSET
        xi = foot + rng.normal(0.0, 0.2, 2)
        if i % 97 == 0:
            xi[i % 2] = np.nan
        t, tau = st.plan.t_ref + float(rng.uniform(0.0, 0.3)), float(rng.uniform(-0.01, 0.3))
        ref = np.array(xi, dtype=float)
        if tau > 0:
            h = tau / 20
            for k in range(20):
                r = foot + st.plan.b_start * float(np.exp(st.omega * ((t + k * h) - st.plan.t_ref)))  # xi_ref
                z = np.clip(foot + st.zmp_gain() * (ref - r), lo, hi)  # zmp_law, on arrays
                ref = ref + h * st.omega * (ref - z)
        got = st.predict_dcm(xi, foot, lo, hi, t, tau)
        assert got.tobytes() == ref.tobytes(), (i, got, ref)


# --- the layer's tick on Python floats: each rewrite against its array formulation, bit for bit ---------------------
# (the array forms below are the layer's code before the rewrite; numpy's element-wise operations, np.clip, np.where,
# its sums of fewer than 8 terms and np.linalg.norm of a 2-vector give the same bits as the same operations on floats)

def _same(got, want) -> bool:
    return np.asarray(got, dtype=float).tobytes() == np.asarray(want, dtype=float).tobytes()


def test_vertical_load_on_floats_gives_the_array_formulation_bit_for_bit():
    """``Stepper.vertical_load``: the corner springs' k d - c d' summed over penetrating corners, as np.where, np.clip
    and numpy's sum of the four, on 2000 random soles (some corners above the ground, some pulling, NaN included)."""
    rng = np.random.default_rng(21)
    st = dcm_stepper()
    for i in range(2000):
        corners = rng.normal(0.0, 0.003, (4, 3))
        vel = rng.normal(0.0, 0.3, (4, 3))
        if i % 101 == 0:
            vel[i % 4, 2] = np.nan
        d = -corners[:, 2]
        f = np.where(d > 0, st.k_contact * d - st.c_contact * vel[:, 2], 0.0)
        want = float(np.clip(f, 0.0, None).sum())
        got = st.vertical_load(corners.tolist(), vel.tolist())
        assert _same(got, want), (i, got, want)


def test_sole_velocities_on_floats_give_points_velocity_bit_for_bit():
    """``Robot.velocities_at`` (v_o + w x (p - o) on floats, from the points ``points_world`` gives on a transform read
    once) against the array form (numpy's products and ``cross_rows``), both soles' centres and corners at 200
    random states of model I; ``points_velocity`` gives the same."""
    import dartpy as dart

    from repro.model.robot import cross_rows, load_robot
    world = dart.dynamics.Frame.World()

    def array_form(body, pts):
        V = np.asarray(body.getSpatialVelocity(world, world))
        T = robot.world_transform(body)
        o = T[:3, 3]
        return V[3:] + cross_rows(V[:3], (pts @ T[:3, :3].T + o) - o)

    robot = load_robot("model_i")
    rng = np.random.default_rng(22)
    n = robot.skel.getNumDofs()
    for i in range(200):
        robot.skel.setPositions(rng.normal(0.0, 0.4, n))
        robot.skel.setVelocities(rng.normal(0.0, 2.0, n))
        for f in robot.feet.values():
            pts = np.vstack([f.centre_local[None], f.corners_local])
            T = robot.world_transform(f.body)
            p = robot.points_world(f.body, pts, T)
            assert _same(p, robot.points_world(f.body, pts))
            assert _same(robot.velocities_at(f.body, p, T), array_form(f.body, pts)), i
            assert _same(robot.velocities_at(f.body, p[:1], T), array_form(f.body, pts)[:1]), i
            assert _same(robot.points_velocity(f.body, pts), array_form(f.body, pts)), i


def test_cross3_gives_np_cross_bit_for_bit():
    """``repro.model.robot.cross3`` on floats against np.cross, 2000 random pairs of 3-vectors."""
    from repro.model.robot import cross3
    rng = np.random.default_rng(23)
    for i in range(2000):
        a, b = rng.normal(0.0, 10.0 ** rng.integers(-3, 3), 3), rng.normal(0.0, 10.0 ** rng.integers(-3, 3), 3)
        assert _same(cross3(a.tolist(), b.tolist()), np.cross(a, b)), i


def test_quintic_on_floats_gives_the_array_formulation_bit_for_bit():
    """``quintic`` (its right-hand side on floats, the solve through np.linalg.solve's gufunc) and ``quintic_eval``
    (the sums on floats) against the array form (np.stack, np.linalg.solve, np.vstack, sums of numpy rows), 2000 random
    paths of 2 axes."""
    rng = np.random.default_rng(24)
    for i in range(2000):
        p0, v0, a0, p1 = rng.normal(0.0, 0.3, 2), rng.normal(0.0, 1.0, 2), rng.normal(0.0, 5.0, 2), rng.normal(0.0, 0.3, 2)
        T = float(rng.uniform(0.005, 1.0)) if i % 50 else 1.0
        d = p1 - p0 - v0 * T - 0.5 * a0 * T * T
        A = np.array([[T ** 3, T ** 4, T ** 5], [3 * T ** 2, 4 * T ** 3, 5 * T ** 4], [6 * T, 12 * T ** 2, 20 * T ** 3]])
        c_ref = np.vstack([p0, v0, 0.5 * a0, np.linalg.solve(A, np.stack([d, -v0 - a0 * T, -a0]))])
        c = quintic(p0.tolist(), tuple(v0.tolist()), a0, p1.tolist(), T)
        assert _same(c, c_ref), i
        t = float(rng.uniform(0.0, T))
        want = (sum(c_ref[k] * t ** k for k in range(6)), sum(k * c_ref[k] * t ** (k - 1) for k in range(1, 6)),
                sum(k * (k - 1) * c_ref[k] * t ** (k - 2) for k in range(2, 6)))
        got = quintic_eval(c, t)
        assert all(_same(g, w) for g, w in zip(got, want)), (i, got, want)


def test_placement_and_bounds_on_floats_give_the_array_formulation_bit_for_bit():
    """``place_dcm``, ``clamp``, ``bound_pd_xy`` and ``dcm_zmp`` on floats against their array forms (numpy's
    element-wise operations, np.clip, np.linalg.norm, ``convex_hull``/``shrink_polygon``/``project_to_polygon``), 2000
    random states: both stances, speed references kept or not, landing points beyond the reach and the width band,
    bounded and free swing forces, ZMPs inside and outside the sole."""
    from repro.control.stepping import bound_pd_xy, other
    from repro.control.support import convex_hull, project_to_polygon, shrink_polygon
    rng = np.random.default_rng(25)
    st = dcm_stepper(dcm_gain=2.0, speed_gain=1.0, lateral_gain=0.8, max_step=0.55, step_width=[0.10, 0.40],
                     zmp_inset=0.02, speed_memory=0.1)
    E = float(np.exp(st.omega * st.cfg.step_time))
    for i in range(2000):
        st.plan.stance = "left" if i % 2 else "right"
        st.plan.b_start, st.plan.t_ref = rng.normal(0.0, 0.15, 2), float(rng.uniform(0.0, 5.0))
        st.plan.bias, st.plan.v_given = rng.normal(0.0, 0.05, 2), float(rng.normal(0.5, 0.5))
        foot = rng.normal(0.0, 0.5, 2)
        lo, hi = foot - HALF + INSET, foot + HALF - INSET
        xi = foot + rng.normal(0.0, 0.3, 2)
        t, tau = st.plan.t_ref + float(rng.uniform(0.0, 0.3)), float(rng.uniform(-0.01, 0.3))
        speed = [None, 1.0, float(rng.normal(0.8, 0.3))][i % 3]
        # place_dcm, as written on arrays
        xiT = st.predict_dcm(xi, foot, lo, hi, t, tau)
        bT = xiT - foot
        b0 = np.empty(2)
        b0[0] = bT[0] / E
        v_keep = speed if speed is not None else (st.plan.v_given if st.cfg.speed_memory > 0 else None)
        if v_keep is not None and np.isfinite(v_keep) and st.cfg.speed_gain > 0:
            b0[0] = b0[0] + st.cfg.speed_gain * (np.array(st.steady_start(v_keep, other(st.plan.stance)))[0] - b0[0])
        dev = bT[1] - np.array(st.steady_start(0.0, st.plan.stance))[1] * E
        b0[1] = np.array(st.steady_start(0.0, other(st.plan.stance)))[1] + (1.0 - st.cfg.lateral_gain) * (dev / E)
        want = (xiT - b0 + st.plan.bias, bT, b0, b0 * E)
        got = st.place_dcm(xi, foot, lo, hi, t, tau, speed)
        assert all(_same(g, w) for g, w in zip(got + (st.plan.want,), want)), i
        # clamp, as written on arrays
        side = 1.0 if i % 4 < 2 else -1.0
        p = want[0] + rng.normal(0.0, 0.3, 2)
        q = np.array(p, dtype=float)
        off = side * (q[1] - foot[1])
        q[1] = foot[1] + side * float(np.clip(off, *st.cfg.step_width))
        rel = q - foot
        n = float(np.linalg.norm(rel))
        if n > st.cfg.max_step:
            q = foot + rel * (st.cfg.max_step / n)
        gq, gn = st.clamp(p, foot, side)
        assert _same(gq, q) and _same(gn, n), i
        # bound_pd_xy, as written on arrays
        target, vel = rng.normal(0.0, 0.1, 3), rng.normal(0.0, 1.0, 3)
        sole, sole_v = target + rng.normal(0.0, 0.05, 3), vel + rng.normal(0.0, 0.5, 3)
        kp, kd, fmax = 4000.0, float(rng.uniform(0.0, 300.0)), float(rng.uniform(50.0, 500.0))
        tg, vl = np.array(target), np.array(vel)
        e, de = tg[:2] - sole[:2], vl[:2] - sole_v[:2]
        f = kp * e + kd * de
        nf = float(np.linalg.norm(f))
        if nf > fmax:
            k = fmax / nf
            tg[:2], vl[:2] = sole[:2] + k * e, sole_v[:2] + k * de
        g_tg, g_vl = bound_pd_xy(tuple(target.tolist()), vel, sole.tolist(), sole_v, fmax, kp, kd)
        assert _same(g_tg, tg) and _same(g_vl, vl), i
        # dcm_zmp, as written on arrays (the sole's corners turned by a random yaw)
        yaw = float(rng.uniform(-0.5, 0.5))
        R = np.array([[np.cos(yaw), -np.sin(yaw)], [np.sin(yaw), np.cos(yaw)]])
        corners = np.c_[(np.array([[1, 1], [1, -1], [-1, -1], [-1, 1]]) * HALF) @ R.T + foot, rng.normal(0.0, 0.002, 4)]
        z = st.zmp_law(xi, st.xi_ref(foot, t), foot)
        hull = shrink_polygon(convex_hull(corners), st.cfg.zmp_inset)
        assert _same(st.dcm_zmp(xi, foot, corners, t), project_to_polygon(np.asarray(z, dtype=float), hull)), i


def test_sole_points_kernel_gives_numpys_products_bit_for_bit():
    """``sole_points_into`` (the compiled tick's soles: ``body_points_into`` and ``body_point``) against numpy's products
    of ``Robot.points_world``'s array form, the sole's five points and its centre alone, both soles at 200 random
    states of model I; a transform that is not DART's column-major array is refused."""
    from repro.control.stepping import sole_points_into
    from repro.model.robot import load_robot
    robot = load_robot("model_i")
    rng = np.random.default_rng(26)
    n = robot.skel.getNumDofs()
    out, centre = np.zeros((5, 3)), np.zeros(3)
    for i in range(200):
        robot.skel.setPositions(rng.normal(0.0, 0.4, n))
        for f in robot.feet.values():
            pts = np.vstack([f.centre_local[None], f.corners_local])
            T = robot.world_transform(f.body)
            sole_points_into(T, pts, out, centre)
            assert _same(out, pts @ T[:3, :3].T + T[:3, 3]), i
            assert _same(centre, (f.centre_local[None] @ T[:3, :3].T + T[:3, 3])[0]), i
    with pytest.raises(ValueError, match="column-major"):
        sole_points_into(np.ascontiguousarray(T), pts, out, centre)


def test_compiled_powers_and_linspace_give_pythons_bit_for_bit():
    """The compiled tick's powers (glibc's pow as ``powf64``) and its np.linspace: ``lift_height`` against its formula
    on Python floats (``**``), ``quintic_into``/``quintic_at`` against ``quintic``/``quintic_eval`` (Python's powers),
    ``linspace_at`` against np.linspace, 2000 random cases each (zero and tiny spans of the linspace included)."""
    from repro.control.stepping import linspace_at, quintic_at, quintic_into

    def minjerk(u):
        u = min(max(u, 0.0), 1.0)
        return (10 * u ** 3 - 15 * u ** 4 + 6 * u ** 5, 30 * u * u - 60 * u ** 3 + 30 * u ** 4,
                60 * u - 180 * u * u + 120 * u ** 3)

    def lift(s, height, sink, rise=0.35, fall=0.55):
        if s < rise:
            m, dm, ddm = minjerk(s / rise)
            return height * m, height * dm / rise, height * ddm / rise ** 2
        if s < fall:
            return height, 0.0, 0.0
        m, dm, ddm = minjerk((s - fall) / (1 - fall))
        span = height + sink
        return height - span * m, -span * dm / (1 - fall), -span * ddm / (1 - fall) ** 2

    rng = np.random.default_rng(27)
    c = np.zeros((6, 2))
    for i in range(2000):
        s, h, sink = float(rng.uniform(-0.1, 1.1)), float(rng.uniform(0.0, 0.1)), float(rng.uniform(0.0, 0.02))
        assert _same(lift_height(s, h, sink), lift(s, h, sink)), i
        p0, v0, a0, p1 = (rng.normal(0.0, 0.5, 2) for _ in range(4))
        T = float(rng.uniform(0.001, 1.0))
        quintic_into(c, *p0, *v0, *a0, *p1, T)
        want = quintic(p0, v0, a0, p1, T)
        assert _same(c, want), i
        t = float(rng.uniform(0.0, T))
        got = [quintic_at(c, k, t) for k in range(2)]
        assert all(_same([g[j] for g in got], w) for j, w in enumerate(quintic_eval(want, t))), i
        start = float(rng.uniform(0.0, 0.3)) if i % 4 != 2 else 0.0
        stop = [float(rng.uniform(0.0, 0.3)), start, 5e-324, np.nextafter(start, 1.0)][i % 4]  # 5e-324 / 5: a zero step
        assert _same([linspace_at(start, stop, k, 6) for k in range(6)], np.linspace(start, stop, 6)), i


def test_sum_over_points_on_floats_gives_numpys_bit_for_bit():
    """The torso counter-rotation's swing force, sum_j f_Fj on floats from 0.0 in order (repro/scenarios/walking.py),
    against numpy's sum over axis 0: the same bits on 6000 random force sets of 1-8 points, signed zeros included
    (numpy's sum starts from 0.0: a lone -0.0 sums to 0.0) and NaN."""
    rng = np.random.default_rng(28)
    for i in range(6000):
        f = rng.normal(0.0, 10.0 ** rng.integers(-3, 4), (1 + i % 8, 3)) * rng.choice([1.0, -1.0, 0.0, -0.0], (1 + i % 8, 3))
        if i % 500 == 0:
            f[0, 0] = np.nan
        s0 = s1 = s2 = 0.0
        for x, y, z in f.tolist():
            s0, s1, s2 = s0 + x, s1 + y, s2 + z
        assert _same([s0, s1, s2], f.sum(axis=0)), i

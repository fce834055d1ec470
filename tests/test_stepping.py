"""The stepping layer (repro.control.stepping, issue 20): each term against its switch, on the truncated LIPM.

The layer plans on the linear inverted pendulum whose ZMP is the CoM projection clipped to the
stance sole (the printed balancing with f_xu = 0). These tests step that pendulum with the
layer's own placement (``Stepper.place``) and measure what each term is there to do: the speed a
push gives kept, the lateral drift removed, a model error learnt. Each term off (or its sign
negated, ``repro.mutations``) leaves the quantity clearly worse. The bounds are the values
measured on the correct program with the margins stated beside them.
"""
import numpy as np
import pytest

from repro.scenarios.walking import WalkingScenario
from repro.schema import ContactCfg, SteppingCfg
from repro.control.stepping import Stepper, lift_height, predict, quintic, quintic_eval

HALF = np.array([0.075, 0.05])  # m, half the sole (model I: 0.15 m x 0.10 m)
MASS = 75.0  # kg, model I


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

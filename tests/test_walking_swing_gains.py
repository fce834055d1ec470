"""Separate vertical swing gains (controller.swing.kp_z / kd_z, a departure used for speed walking)."""
from pathlib import Path

import numpy as np
import pytest

from repro.config import load_config
from repro.control.controller import Controller, References, swing_gains
from repro.control.swing import FloatingTarget
from repro.model.pose import stand
from repro.model.robot import load_robot

CONFIGS = Path(__file__).resolve().parent.parent / "configs"


def _swing_forces(overrides, offset, target_velocity=(0.0, 0.0, 0.0)):
    """f_F (4 x 3, N) the controller commands at the left sole's corners, standing at rest on the right sole,
    with each corner's target displaced by ``offset`` (m) and moving at ``target_velocity`` (m/s)."""
    cfg = load_config(CONFIGS / "push_walking.yaml", ["scenario.pushes=[]", *overrides])
    robot = load_robot(cfg.model)
    stand(robot, cfg.initial.knee)
    foot = robot.feet["left"]
    r_F = robot.points_world(foot.body, foot.corners_local)
    assert np.abs(robot.points_velocity(foot.body, foot.corners_local)).max() < 1e-12  # at rest
    ft = FloatingTarget("left_foot", foot.corners_local, r_F + np.asarray(offset), np.tile(target_velocity, (4, 1)))
    refs = References(com=np.array([np.nan, np.nan, robot.com()[2]]), com_velocity=np.array([np.nan, np.nan, 0.0]),
                      support=("right",), floating=[ft])
    return Controller(robot, cfg.controller).compute(refs).f_F


def test_swing_gains_are_the_papers_scalars_unless_the_vertical_is_set():
    cfg = load_config(CONFIGS / "push_walking.yaml")
    assert cfg.controller.swing.kp_z is None and cfg.controller.swing.kd_z is None  # Fig. 11's config: as printed
    assert swing_gains(cfg.controller.swing) == (1000.0, 50.0)
    kp, kd = swing_gains(load_config(CONFIGS / "speed_walking.yaml").controller.swing)  # Fig. 12's: the departure
    np.testing.assert_array_equal(kp, [1000.0, 1000.0, 2139.0])
    np.testing.assert_array_equal(kd, [32.83, 32.83, 78.41])
    cfg = load_config(CONFIGS / "push_walking.yaml", ["controller.swing.kp_z=2000"])
    kp, kd = swing_gains(cfg.controller.swing)
    np.testing.assert_array_equal(kp, [1000.0, 1000.0, 2000.0])
    np.testing.assert_array_equal(kd, [50.0, 50.0, 50.0])  # kd_z unset: the horizontal kd


def test_vertical_gains_act_on_the_vertical_only():
    """A target 1 cm ahead, 2 cm right and 3 cm up of each corner, the sole at rest: eq. 14 per axis."""
    offset = np.array([0.01, -0.02, 0.03])
    paper = _swing_forces([], offset)
    np.testing.assert_allclose(paper, np.tile(1000.0 * offset, (4, 1)), atol=1e-9)
    stiff = _swing_forces(["controller.swing.kp_z=3000", "controller.swing.kd_z=100"], offset)
    np.testing.assert_allclose(stiff, np.tile([10.0, -20.0, 90.0], (4, 1)), atol=1e-9)
    # the damping term: a target moving at (0.5, 0, -0.2) m/s, no position error
    moving = _swing_forces(["controller.swing.kp_z=3000", "controller.swing.kd_z=100"], np.zeros(3), (0.5, 0.0, -0.2))
    np.testing.assert_allclose(moving, np.tile([50.0 * 0.5, 0.0, 100.0 * -0.2], (4, 1)), atol=1e-9)


@pytest.mark.parametrize("bad", ["controller.swing.kp_z=-1", "controller.swing.kd_z=-5"])
def test_negative_vertical_gains_are_rejected(bad):
    from repro.errors import ConfigError
    with pytest.raises(ConfigError):
        load_config(CONFIGS / "speed_walking.yaml", [bad])

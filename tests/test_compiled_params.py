"""Every controller config field reaches the compiled tick's parameters.

The tick (``repro.control.controller.tick_forces`` / ``tick_torques``, run by both loops) reads its
gains from one parameter vector ``par`` and the joint damping D of eq. 12 from an array, both filled
in ``Controller.__init__``. A field the constructor forgets would leave both loops running the
default whatever the config says. Here each leaf field of the controller sections the tick reads is
changed on its own, and the arrays the tick gets must change with it.
"""
from __future__ import annotations

import typing

import numpy as np
import pytest
from pydantic import BaseModel

from repro.schema import ControllerCfg
from repro.control.controller import Controller
from repro.model.robot import load_robot

# Sections the compiled tick reads through ``par`` and ``damping``. ``distribution`` picks the loop's
# path (pinv in the tick, or the QP between tick_forces and tick_torques) and ``qp`` is read from the
# same ControllerCfg object by the one QP implementation (repro.control.qp), so neither is copied.
TICK_SECTIONS = ("com", "gaf", "damping", "attitude", "pelvis", "swing", "yaw")
# Fields of those sections that are not the tick's: read by the scenario, which hands both loops the
# same floating points (repro/scenarios/reach.py and walking.py choose corners or the centre).
SCENARIO_FIELDS = {"swing.points"}


def _leaves(model: type[BaseModel], prefix: str = ""):
    for name, field in model.model_fields.items():
        ann = field.annotation
        if isinstance(ann, type) and issubclass(ann, BaseModel):
            yield from _leaves(ann, f"{prefix}{name}.")
        else:
            yield f"{prefix}{name}", field


def _changed(value, field):
    """A valid value other than ``value`` for ``field``."""
    ann = field.annotation
    if typing.get_origin(ann) is typing.Literal:
        return next(v for v in typing.get_args(ann) if v != value)
    if isinstance(value, bool):
        return not value
    if isinstance(value, list):
        return [v * 0.5 + 0.25 for v in value]
    if value is None:
        return 123.0
    return value * 2.0 + 1.0


def _with(cfg: ControllerCfg, path: str, value) -> ControllerCfg:
    data = cfg.model_dump()
    node = data
    *parents, leaf = path.split(".")
    for p in parents:
        node = node[p]
    node[leaf] = value
    return ControllerCfg.model_validate(data)


def _get(cfg, path):
    for p in path.split("."):
        cfg = getattr(cfg, p)
    return cfg


FIELDS = [path for path, _ in _leaves(ControllerCfg) if path.split(".")[0] in TICK_SECTIONS and path not in SCENARIO_FIELDS]


@pytest.fixture(scope="module")
def robot():
    return load_robot("model_ii")  # model II: the arms' damping has joints to act on


@pytest.mark.parametrize("path", FIELDS)
def test_field_reaches_compiled_parameters(robot, path):
    base = ControllerCfg()
    field = dict(_leaves(ControllerCfg))[path]
    changed = _with(base, path, _changed(_get(base, path), field))
    a, b = Controller(robot, base), Controller(robot, changed)
    _, par_a, damp_a, *_ = a.fixed
    _, par_b, damp_b, *_ = b.fixed
    assert not (np.array_equal(par_a, par_b) and np.array_equal(damp_a, damp_b)), \
        f"controller.{path} changed from {_get(base, path)!r} to {_get(changed, path)!r} but the compiled tick's par and damping did not"


def test_every_tick_section_has_fields():
    """The list is not empty by accident (a renamed section would silently drop its fields)."""
    sections = {p.split(".")[0] for p in FIELDS}
    assert sections == set(TICK_SECTIONS)


def test_pack_refs_puts_each_reference_in_its_named_field():
    """pack_refs writes through the record's float view: each References field must land in the REFS field the
    tick reads (a layout change of REFS would shift them)."""
    from repro.control.controller import REFS, References, pack_refs

    refs = References(com=np.array([1.0, 2.0, 3.0]), com_velocity=np.array([4.0, 5.0, 6.0]),
                      com_acceleration=np.array([7.0, 8.0, 9.0]), torso_rpy=np.array([10.0, 11.0, 12.0]),
                      torso_rate=np.array([13.0, 14.0, 15.0]), yaw=16.0)
    out = np.full(1, np.nan, dtype=REFS)
    pack_refs(refs, out.view(np.float64))
    r = out[0]
    for name, want in (("com", refs.com), ("vel", refs.com_velocity), ("acc", refs.com_acceleration),
                       ("rpy", refs.torso_rpy), ("rate", refs.torso_rate)):
        assert r[name].tolist() == want.tolist(), name
    assert r["yaw"] == 16.0


def test_pack_floating_clears_the_slots_a_tick_does_not_use(robot):
    """A tick with one floating body after one with two: the second slot is empty again (k = 0, no ankle joints)."""
    from repro.control.controller import FLOATING, MAX_FLOATING, MAX_FLOATING_POINTS
    from repro.control.swing import FloatingTarget

    ctrl = Controller(robot, ControllerCfg())
    fl = np.zeros(MAX_FLOATING, dtype=FLOATING)
    flo = np.zeros((MAX_FLOATING, 3, MAX_FLOATING_POINTS, 3))
    foot = robot.feet["left"]
    pts = foot.corners_local

    def target(side):
        return FloatingTarget(f"{side}_foot", pts, pts + 1.0, np.zeros_like(pts), flat=True)

    ctrl.pack_floating([target("left"), target("right")], fl, flo)
    assert fl["k"].tolist()[:2] == [4, 4] and all(fl["joints"][1] >= 0)
    ctrl.pack_floating([target("left")], fl, flo)
    assert fl["k"].tolist() == [4, 0, 0, 0] and fl["flat"].tolist() == [True, False, False, False]
    assert fl["joints"][1:].tolist() == [[-1] * 3] * 3 and all(fl["joints"][0] >= 0)

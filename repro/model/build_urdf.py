"""Writes the URDF of simulation model I (paper Sec. V-A, Fig. 1(b)).

The paper gives only the masses (75 kg = 2 x 14.2 kg legs + 7.5 kg base + 39.1 kg HAT), the hip
height (0.7 m) and the sole (0.10 m wide, 0.15 m long, 0.01 m thick). Everything else here is a
documented choice with human proportions:

- Base (pelvis) frame at the hip-joint height; the hips sit at y = +-0.09 m.
- Torso: a 3-DOF joint 0.10 m above the pelvis frame, as three revolute joints
  yaw (z) -> roll (x) -> pitch (y) with two light links between them; HAT centre of mass
  0.30 m above the torso joint.
- Leg (7 DOF): hip yaw (z), hip roll (x), hip pitch (y), knee pitch (y), ankle yaw (z, along the
  shank: the tibial rotation), ankle pitch (y), ankle roll (x). Thigh 0.32 m, shank 0.32 m,
  ankle 0.06 m above the sole's bottom, so the hip is 0.70 m above the ground with straight
  legs. The 7th joint gives each leg a 1-DOF internal motion (knee swivel) which the joint
  damping D of eq. 12 suppresses, as the paper intends.
- Knee limit [0.02, 2.4] rad: no hyperextension (a positive knee angle bends the knee backward).
- Sole: a box 0.15 (x) x 0.10 (y) x 0.01 (z) m whose back edge is 0.05 m behind the ankle.

Run ``python -m repro.model.build_urdf`` to rewrite ``model_i.urdf``; the file is committed and
the loader checks its masses, so an edit here without a rewrite is caught by the tests.
"""
from __future__ import annotations

from pathlib import Path

HIP_Y = 0.09  # m, lateral hip offset from the pelvis centre
THIGH = 0.32  # m
SHANK = 0.32  # m
ANKLE_HEIGHT = 0.06  # m, ankle axis above the sole's bottom face
SOLE_LENGTH, SOLE_WIDTH, SOLE_THICKNESS = 0.15, 0.10, 0.01  # m
SOLE_BACK = 0.05  # m, heel behind the ankle
TORSO_JOINT_Z = 0.10  # m above the pelvis frame
HAT_COM_Z = 0.30  # m above the torso joint

# kg; legs 14.2 each, pelvis 7.5, HAT 39.1 (its two light links included)
PELVIS_MASS = 7.5
HAT_LINK_MASS = 0.05
HAT_MASS = 39.1 - 2 * HAT_LINK_MASS
LEG_MASSES = {
    "hip_yaw_link": 0.4, "hip_roll_link": 0.4, "thigh": 6.8, "shank": 4.2,
    "ankle_yaw_link": 0.3, "ankle_pitch_link": 0.3, "foot": 1.8,
}
KNEE_LIMITS = (0.02, 2.4)  # rad
EFFORT = 1000.0  # N m, not enforced by DART; documentation of the actuator class
VELOCITY = 30.0  # rad/s


def _box_inertia(m: float, a: float, b: float, c: float) -> tuple[float, float, float]:
    """Principal inertias (kg m^2) of a solid box of mass m and edges a, b, c (m)."""
    return (m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12)


def _link(name: str, m: float, com: tuple, dims: tuple, visual: str = "") -> str:
    ixx, iyy, izz = _box_inertia(m, *dims)
    x, y, z = com
    return (
        f'  <link name="{name}">\n'
        f'    <inertial><origin xyz="{x:g} {y:g} {z:g}"/><mass value="{m:g}"/>\n'
        f'      <inertia ixx="{ixx:.6g}" iyy="{iyy:.6g}" izz="{izz:.6g}" ixy="0" ixz="0" iyz="0"/>'
        f"</inertial>\n{visual}  </link>\n"
    )


def _joint(name: str, parent: str, child: str, xyz: tuple, axis: str, limits=(-3.0, 3.0)) -> str:
    x, y, z = xyz
    lo, hi = limits
    return (
        f'  <joint name="{name}" type="revolute">\n'
        f'    <parent link="{parent}"/><child link="{child}"/>\n'
        f'    <origin xyz="{x:g} {y:g} {z:g}"/><axis xyz="{axis}"/>\n'
        f'    <limit lower="{lo:g}" upper="{hi:g}" effort="{EFFORT:g}" velocity="{VELOCITY:g}"/>\n'
        f"  </joint>\n"
    )


def _sole_geometry() -> str:
    cx = SOLE_LENGTH / 2 - SOLE_BACK
    cz = -ANKLE_HEIGHT + SOLE_THICKNESS / 2
    box = f'<box size="{SOLE_LENGTH:g} {SOLE_WIDTH:g} {SOLE_THICKNESS:g}"/>'
    origin = f'<origin xyz="{cx:g} 0 {cz:g}"/>'
    return (
        f"    <visual>{origin}<geometry>{box}</geometry></visual>\n"
        f"    <collision>{origin}<geometry>{box}</geometry></collision>\n"
    )


def _leg(side: str, sign: float) -> str:
    """The 7-DOF leg on one side (sign +1 left, -1 right); the same code serves both."""
    p = f"{side}_"
    m = LEG_MASSES
    out = _joint(p + "hip_yaw", "pelvis", p + "hip_yaw_link", (0, sign * HIP_Y, 0), "0 0 1", (-1.0, 1.0))
    out += _link(p + "hip_yaw_link", m["hip_yaw_link"], (0, 0, 0), (0.06, 0.06, 0.06))
    out += _joint(p + "hip_roll", p + "hip_yaw_link", p + "hip_roll_link", (0, 0, 0), "1 0 0", (-0.8, 0.8))
    out += _link(p + "hip_roll_link", m["hip_roll_link"], (0, 0, 0), (0.06, 0.06, 0.06))
    out += _joint(p + "hip_pitch", p + "hip_roll_link", p + "thigh", (0, 0, 0), "0 1 0", (-2.0, 1.0))
    out += _link(p + "thigh", m["thigh"], (0, 0, -THIGH / 2), (0.12, 0.12, THIGH))
    out += _joint(p + "knee_pitch", p + "thigh", p + "shank", (0, 0, -THIGH), "0 1 0", KNEE_LIMITS)
    out += _link(p + "shank", m["shank"], (0, 0, -SHANK / 2), (0.09, 0.09, SHANK))
    out += _joint(p + "ankle_yaw", p + "shank", p + "ankle_yaw_link", (0, 0, -SHANK), "0 0 1", (-1.0, 1.0))
    out += _link(p + "ankle_yaw_link", m["ankle_yaw_link"], (0, 0, 0), (0.05, 0.05, 0.05))
    out += _joint(p + "ankle_pitch", p + "ankle_yaw_link", p + "ankle_pitch_link", (0, 0, 0), "0 1 0", (-1.2, 1.2))
    out += _link(p + "ankle_pitch_link", m["ankle_pitch_link"], (0, 0, 0), (0.05, 0.05, 0.05))
    out += _joint(p + "ankle_roll", p + "ankle_pitch_link", p + "foot", (0, 0, 0), "1 0 0", (-0.8, 0.8))
    foot_com = (SOLE_LENGTH / 2 - SOLE_BACK, 0, -ANKLE_HEIGHT / 2)
    out += _link(p + "foot", m["foot"], foot_com, (SOLE_LENGTH, SOLE_WIDTH, ANKLE_HEIGHT), _sole_geometry())
    return out


def model_i_urdf() -> str:
    """The URDF text of model I."""
    out = '<?xml version="1.0"?>\n<!-- Model I of Hyon & Cheng (2006). Written by repro/model/build_urdf.py: do not edit. -->\n'
    out += '<robot name="model_i">\n'
    out += _link("pelvis", PELVIS_MASS, (0, 0, 0.03), (0.14, 0.26, 0.12))
    out += _joint("torso_yaw", "pelvis", "torso_yaw_link", (0, 0, TORSO_JOINT_Z), "0 0 1", (-1.0, 1.0))
    out += _link("torso_yaw_link", HAT_LINK_MASS, (0, 0, 0), (0.04, 0.04, 0.04))
    out += _joint("torso_roll", "torso_yaw_link", "torso_roll_link", (0, 0, 0), "1 0 0", (-0.8, 0.8))
    out += _link("torso_roll_link", HAT_LINK_MASS, (0, 0, 0), (0.04, 0.04, 0.04))
    out += _joint("torso_pitch", "torso_roll_link", "hat", (0, 0, 0), "0 1 0", (-0.8, 1.2))
    out += _link("hat", HAT_MASS, (0, 0, HAT_COM_Z), (0.25, 0.40, 0.60))
    for side, sign in (("left", 1.0), ("right", -1.0)):
        out += _leg(side, sign)
    return out + "</robot>\n"


MODEL_I_PATH = Path(__file__).with_name("model_i.urdf")

if __name__ == "__main__":
    MODEL_I_PATH.write_text(model_i_urdf())
    print(f"wrote {MODEL_I_PATH}")

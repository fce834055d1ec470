"""A small URDF reader for the symbolic model: the kinematic tree, masses and collision boxes.

Reads the same file DART loads (``repro/model/*.urdf``), so the CasADi model is not a second,
hand-written copy of the robot. Only what the checks need is read: joint type, parent, child,
origin (xyz, rpy), axis; link inertial origin (xyz), mass and inertia; box collision shapes (origin and
size). Lengths in m, angles in rad, masses in kg. The root link (the child of no joint) is the
floating base.
"""
from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from repro.errors import ModelError

MOVABLE = ("revolute", "continuous", "prismatic")
KNOWN_TYPES = MOVABLE + ("fixed",)


def rpy_matrix(rpy) -> np.ndarray:
    """Rotation of a URDF ``rpy`` triple: R = Rz(yaw) Ry(pitch) Rx(roll) (fixed axes x, y, z)."""
    r, p, y = (float(v) for v in rpy)
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    Rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    Ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    Rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return Rz @ Ry @ Rx


@dataclass(frozen=True)
class Origin:
    """A URDF <origin>: translation xyz (m) and rotation R (3 x 3) from rpy (rad)."""

    xyz: np.ndarray
    R: np.ndarray


@dataclass(frozen=True)
class Joint:
    name: str
    type: str  # one of KNOWN_TYPES
    parent: str
    child: str
    origin: Origin  # child joint frame in the parent link frame
    axis: np.ndarray  # unit vector in the joint frame
    limits: tuple[float, float] | None  # (lower, upper), rad or m; None for continuous / fixed


@dataclass(frozen=True)
class Box:
    origin: Origin  # box centre and orientation in the link frame
    size: np.ndarray  # (x, y, z) edge lengths, m


@dataclass(frozen=True)
class Link:
    name: str
    mass: float  # kg (0 when the link has no <inertial>)
    com: np.ndarray  # inertial origin xyz in the link frame, m
    boxes: tuple[Box, ...] = ()  # collision boxes
    inertia: np.ndarray = field(default_factory=lambda: np.zeros((3, 3)))  # about the CoM, link axes, kg m^2


@dataclass(frozen=True)
class UrdfModel:
    path: Path
    root: str  # the floating-base link
    links: dict[str, Link]
    joints: tuple[Joint, ...]  # in file order
    children: dict[str, tuple[Joint, ...]] = field(default_factory=dict)  # link -> joints out of it

    @property
    def movable_joints(self) -> list[str]:
        return [j.name for j in self.joints if j.type in MOVABLE]

    @property
    def mass(self) -> float:
        return sum(link.mass for link in self.links.values())

    def with_mass(self, link: str, mass: float) -> "UrdfModel":
        """A copy with one link's mass replaced (kg): lets a test perturb the model."""
        links = dict(self.links)
        links[link] = replace(links[link], mass=float(mass))
        return replace(self, links=links)


def _vector(elem, attr: str, default: str, path: Path, what: str) -> np.ndarray:
    text = default if elem is None else elem.get(attr, default)
    try:
        v = np.array([float(s) for s in text.split()])
    except ValueError:
        raise ModelError(f"{path}: {what}: {attr}={text!r} is not a list of numbers") from None
    if v.shape != (3,):
        raise ModelError(f"{path}: {what}: {attr}={text!r} must have 3 numbers")
    return v


def _origin(elem, path: Path, what: str) -> Origin:
    o = None if elem is None else elem.find("origin")
    return Origin(_vector(o, "xyz", "0 0 0", path, what), rpy_matrix(_vector(o, "rpy", "0 0 0", path, what)))


def parse_urdf(path: str | Path) -> UrdfModel:
    """Read a URDF file into a UrdfModel; raises ModelError naming the file on a bad file."""
    path = Path(path)
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as exc:
        raise ModelError(f"{path}: cannot read URDF ({exc})") from None
    links: dict[str, Link] = {}
    for el in root.findall("link"):
        name = el.get("name")
        inertial = el.find("inertial")
        mass_el = None if inertial is None else inertial.find("mass")
        mass = 0.0 if mass_el is None else float(mass_el.get("value"))
        com = _origin(inertial, path, f"link {name} inertial").xyz if inertial is not None else np.zeros(3)
        inertia = np.zeros((3, 3))
        iel = None if inertial is None else inertial.find("inertia")
        if iel is not None:
            try:
                ixx, iyy, izz, ixy, ixz, iyz = (float(iel.get(k, "0")) for k in ("ixx", "iyy", "izz", "ixy", "ixz", "iyz"))
            except ValueError:
                raise ModelError(f"{path}: link {name} inertia: not numbers") from None
            inertia = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
        boxes = []
        for col in el.findall("collision"):
            box = col.find("geometry/box")
            if box is not None:
                boxes.append(Box(_origin(col, path, f"link {name} collision"), _vector(box, "size", "", path, f"link {name} box")))
        links[name] = Link(name, mass, com, tuple(boxes), inertia)
    joints = []
    for el in root.findall("joint"):
        name, jtype = el.get("name"), el.get("type")
        if jtype not in KNOWN_TYPES:
            raise ModelError(f"{path}: joint {name}: type {jtype!r} not supported (known: {', '.join(KNOWN_TYPES)})")
        parent, child = el.find("parent").get("link"), el.find("child").get("link")
        for link in (parent, child):
            if link not in links:
                raise ModelError(f"{path}: joint {name}: link {link!r} is not defined")
        axis = _vector(el.find("axis"), "xyz", "1 0 0", path, f"joint {name} axis")
        if jtype in MOVABLE and np.linalg.norm(axis) < 1e-12:
            raise ModelError(f"{path}: joint {name}: zero axis")
        lim = el.find("limit")
        limits = None
        if jtype in ("revolute", "prismatic") and lim is not None:
            limits = (float(lim.get("lower", "0")), float(lim.get("upper", "0")))
        joints.append(Joint(name, jtype, parent, child, _origin(el, path, f"joint {name}"),
                            axis / max(np.linalg.norm(axis), 1e-300), limits))
    roots = sorted(set(links) - {j.child for j in joints})
    if len(roots) != 1:
        raise ModelError(f"{path}: expected one root link, found {roots}")
    children = {name: tuple(j for j in joints if j.parent == name) for name in links}
    return UrdfModel(path, roots[0], links, tuple(joints), children)

"""Stick figures of the robot from trace rows, for the animation-frame figures (Figs. 6, 8, 9, 11).

A trace row's root pose and ``q_<joint>`` columns set the model's configuration
(``repro.model.kinematics``); the kinematic tree of the URDF gives the segments, so any model
(model I, model II with arms) is drawn without model-specific code. Two projections:

- ``side``: the x-z plane seen from the robot's right (x to the right, z up); the right limbs
  are the near ones, drawn dark and in front, the left limbs light and behind.
- ``front``: the y-z plane seen from in front of the robot (y, the robot's left, to the right).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from repro.errors import ReproError
from repro.model.kinematics import body_positions, skeleton_segments
from repro.model.robot import SIDES, Robot, load_robot

BASE_POSE_COLUMNS = ["base_x", "base_y", "base_z", "base_qw", "base_qx", "base_qy", "base_qz"]
VIEWS = {"side": (0, 2), "front": (1, 2)}  # world axes shown horizontally and vertically
HEAD_BODIES = ("hat", "head")  # leaf bodies whose tip gets a head circle
HEAD_RADIUS = 0.06  # m

# Line colours per limb side (side view: the right limbs are nearer the viewer).
LIMB_COLOUR = {"right": "0.0", "centre": "0.0", "left": "0.55"}
LIMB_ZORDER = {"right": 4, "centre": 3, "left": 2}
SOLE_FILL = "0.8"

# The balance markers of Fig. 6 (paper: "two red markers show CoM and gCoM, while yellow and
# green ones indicate the desired ZMP and actual ZMP"). Sizes decrease so overlapping ground
# markers stay visible: desired ZMP largest, then actual ZMP, then gCoM on top.
MARKERS = {
    "com": {"marker": "o", "ms": 4.5, "mfc": "red", "mec": "darkred", "label": "CoM"},
    "gcom": {"marker": "o", "ms": 3.0, "mfc": "red", "mec": "darkred", "label": "gCoM"},
    "zmp_des": {"marker": "D", "ms": 6.0, "mfc": "gold", "mec": "0.3", "label": "desired ZMP"},
    "zmp": {"marker": "^", "ms": 4.5, "mfc": "limegreen", "mec": "darkgreen", "label": "actual ZMP"},
}


def side_of(body_name: str) -> str:
    """``left``, ``right`` or ``centre`` from a body name's prefix."""
    for side in SIDES:
        if body_name.startswith(side + "_"):
            return side
    return "centre"


@dataclass
class StickFigure:
    """Draws a robot model at the configurations of trace rows."""

    robot: Robot
    segments: list[tuple[str, str]] = field(default_factory=list)

    @classmethod
    def load(cls, model: str) -> "StickFigure":
        robot = load_robot(model)
        return cls(robot, skeleton_segments(robot))

    def positions(self, row: pd.Series) -> dict[str, np.ndarray]:
        """World positions (m) of the figure's points at one trace row (see ``body_positions``)."""
        names = ["q_" + n for n in self.robot.joint_names]
        missing = [c for c in BASE_POSE_COLUMNS + names if c not in row.index]
        if missing:
            raise ReproError(f"trace has no columns {missing[:4]} for model {self.robot.name}")
        return body_positions(self.robot, row[BASE_POSE_COLUMNS].to_numpy(float), row[names].to_numpy(float))

    def draw(self, ax, P: dict[str, np.ndarray], view: str = "side", offset: float = 0.0, lw: float = 1.4) -> None:
        """Draw the figure at positions ``P`` on ``ax``, shifted by ``offset`` m horizontally."""
        if view not in VIEWS:
            raise ReproError(f"view {view!r}: unknown (known: {', '.join(VIEWS)})")
        h, v = VIEWS[view]

        def xy(p):
            p = np.atleast_2d(p)
            return p[:, h] + offset, p[:, v]

        for side in SIDES:
            self._draw_foot(ax, P, side, view, xy, lw)
        for a, b in self.segments:
            s = side_of(b)
            x, y = xy(np.vstack([P[a], P[b]]))
            width = 2.2 * lw if s == "centre" and b.endswith("_tip") else lw
            ax.plot(x, y, color=LIMB_COLOUR[s], lw=width, solid_capstyle="round", zorder=LIMB_ZORDER[s])
        joints = {}
        for a, b in self.segments:
            for name in (a, b):
                if not name.endswith("_tip"):
                    joints[tuple(np.round(P[name], 6))] = side_of(name)
        for p, s in joints.items():
            x, y = xy(np.array(p))
            ax.plot(x, y, "o", ms=2.2, mfc="white", mec=LIMB_COLOUR[s], mew=0.6, zorder=LIMB_ZORDER[s] + 0.5)
        for name in HEAD_BODIES:
            if name + "_tip" in P:
                x, y = xy(P[name + "_tip"])
                ax.add_patch(_circle((x[0], y[0]), HEAD_RADIUS, zorder=LIMB_ZORDER["centre"] + 1, lw=lw * 0.8))

    def _draw_foot(self, ax, P, side, view, xy, lw) -> None:
        """A foot as the triangle ankle-heel-toe (side view) or ankle-inner-outer (front view)."""
        tri, ends = foot_points(P, side, view)
        x, y = xy(tri)
        ax.fill(x, y, facecolor=SOLE_FILL, edgecolor=LIMB_COLOUR[side], lw=0.6 * lw, zorder=LIMB_ZORDER[side] - 0.5)
        x, y = xy(ends)
        ax.plot(x, y, color=LIMB_COLOUR[side], lw=2.0 * lw, solid_capstyle="butt", zorder=LIMB_ZORDER[side])


def foot_points(P: dict[str, np.ndarray], side: str, view: str) -> tuple[np.ndarray, np.ndarray]:
    """World points (m) of a drawn foot: the triangle ankle-heel-toe (side view) or ankle-inner-outer
    (front view), 3 x 3, and the sole's two ends of that triangle, 2 x 3."""
    c = P[f"{side}_sole_corners"]  # heel-right, heel-left, toe-left, toe-right
    if view == "side":
        ends = np.vstack([(c[0] + c[1]) / 2, (c[2] + c[3]) / 2])
    else:
        ends = np.vstack([(c[0] + c[3]) / 2, (c[1] + c[2]) / 2])
    return np.vstack([P[f"{side}_foot"], ends]), ends


def _circle(centre, radius, **kw):
    from matplotlib.patches import Circle

    return Circle(centre, radius, facecolor="white", edgecolor="black", **kw)


def draw_balance_markers(ax, row: pd.Series, view: str = "side", offset: float = 0.0) -> None:
    """CoM, ground-projected CoM (gCoM), desired and actual ZMP of one trace row (Fig. 6).

    The CoM is joined to its ground projection by a dotted line. A NaN ZMP (flight) is skipped.
    """
    h, _ = VIEWS[view]
    axis = "xyz"[h]
    com_h, com_z = row[f"com_{axis}"] + offset, row["com_z"]
    ax.plot([com_h, com_h], [0.0, com_z], ":", color="red", lw=0.6, zorder=5)
    points = {"zmp_des": (row[f"zmp_{axis}_des"] + offset, 0.0), "zmp": (row[f"zmp_{axis}"] + offset, 0.0),
              "gcom": (com_h, 0.0), "com": (com_h, com_z)}
    for k, (x, y) in points.items():
        if np.isfinite(x):
            m = {key: val for key, val in MARKERS[k].items() if key != "label"}
            ax.plot([x], [y], ls="none", mew=0.5, zorder=6 + list(points).index(k) * 0.1, **m)


def marker_legend_handles():
    """Legend handles for ``draw_balance_markers``."""
    from matplotlib.lines import Line2D

    return [Line2D([], [], ls="none", mew=0.5, **m) for m in MARKERS.values()]


def draw_sole_zoom(ax, row: pd.Series, P: dict[str, np.ndarray], centre: float, z: float, scale: float = 3.0,
                   offset: float = 0.0) -> None:
    """A magnified side view of the support soles' x extent at height ``z`` with the ground markers.

    The heel-to-toe span of the soles (world x, m) is drawn ``scale`` times enlarged around the
    world x ``centre`` (m), shifted by ``offset``, together with gCoM and both ZMPs, so that their
    few-centimetre differences, invisible at full-body scale, can be read.
    """
    corners = np.vstack([P[f"{s}_sole_corners"] for s in SIDES])
    heel, toe = corners[:, 0].min(), corners[:, 0].max()

    def zoom(x):
        return (x - centre) * scale + centre + offset

    ax.plot([zoom(heel), zoom(toe)], [z, z], color=SOLE_FILL, lw=3.0, solid_capstyle="butt", zorder=1)
    ax.plot([zoom(heel)] * 2, [z - 0.012, z + 0.012], color="0.4", lw=0.5, zorder=1)
    ax.plot([zoom(toe)] * 2, [z - 0.012, z + 0.012], color="0.4", lw=0.5, zorder=1)
    for k, x in (("zmp_des", row["zmp_x_des"]), ("zmp", row["zmp_x"]), ("gcom", row["com_x"])):
        if np.isfinite(x):
            m = {key: val for key, val in MARKERS[k].items() if key != "label"}
            ax.plot([zoom(x)], [z], ls="none", mew=0.5, zorder=6, **m)


def draw_scale_bar(ax, x: float, z: float, length: float = 0.2) -> None:
    """A horizontal bar of ``length`` m at (x, z), labelled."""
    ax.plot([x, x + length], [z, z], color="black", lw=1.2, solid_capstyle="butt")
    ax.text(x + length / 2, z + 0.02, f"{length:g} m", ha="center", va="bottom")


def draw_ground(ax, x0: float, x1: float) -> None:
    """The ground line z = 0 from x0 to x1 (m) with hatching below it."""
    from matplotlib.patches import Rectangle

    ax.plot([x0, x1], [0.0, 0.0], color="black", lw=0.8, zorder=1)
    ax.add_patch(Rectangle((x0, -0.04), x1 - x0, 0.04, facecolor="none", edgecolor="0.5", hatch="////",
                           lw=0.0, zorder=0))


def finish_frame_axes(ax, x0: float, x1: float, z0: float, z1: float) -> None:
    """An axes of stick-figure frames: limits (m), equal scales, no axis lines."""
    ax.set_xlim(x0, x1)
    ax.set_ylim(z0, z1)
    ax.set_aspect("equal")
    ax.set_axis_off()


def frame_legend(fig, handles, ncol: int) -> None:
    """The markers' legend in one row above a figure of frames."""
    fig.legend(handles, [h.get_label() for h in handles], loc="lower center", ncol=ncol, bbox_to_anchor=(0.5, 1.0),
               handletextpad=0.3, columnspacing=1.5)

"""Figs. 11 and 12: symmetric walking (Sec. IV, V-C, model I) pushed on the base, and with speed control.

Fig. 11 (paper): "The 3D symmetric walking simulation demonstrating its passivity against
external force: During steady walking of 0.5 m/s, the robot is suddenly pushed from front by
1500 N, then pushed 1500 N from back, 1000 N from left, and 1000 N from right and 500 N from left
successively. The forces are applied to the base link (the application time is 0.1 s)."
(a) "Pushing from forward and backward", (b) "Pushing from left, right and left", (c) "The time
history of the CoM velocities and the torso orientations".
Fig. 12 (paper): "The 3D symmetric walking with speed control. Even a large disturbance is
applied (-1500 N during 4 - 4.1 s), the speed is converging to the desired value (1 m/s)."

What is read from the trace (shared/CONTRACT.md): the pushes from ``push_x, push_y`` (each row
is the mean force over the log period ending at its time, so a push's edges are recovered to
a fraction of a period, ``push_intervals``), the footprints from ``lfoot_contact`` /
``rfoot_contact`` going 0 -> 1 (``touchdowns``), the CoM velocity, the torso angles.

"From front" names where the pusher stands: a force pointing backwards (-x), as the paper's
Fig. 12 "-1500 N" push.

Differs from the paper: the figures are lost from the text; the layouts are our reading of the
captions. Fig. 11 (c) gets a top view of the footprints and the CoM path (our addition, to show
the robot "walks to the direction of the external force"); Fig. 12 adds the mean forward
velocity of each step (CoM displacement between touchdowns over their interval).
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.lines import Line2D
from matplotlib.patches import FancyArrowPatch, Polygon

from repro.errors import ReproError
from repro.model.robot import SIDES, load_robot
from repro.plots.common import (ACTUAL, COLUMN_WIDTH, DESIRED, PAGE_WIDTH, Run, nearest_rows, new_figure,
                                read_run, save_png, status_note, styled)
from repro.plots.stick import (LIMB_COLOUR, StickFigure, draw_balance_markers, draw_ground, draw_scale_bar,
                               finish_frame_axes, frame_legend, marker_legend_handles)

PUSH_SHADE = {"color": "mistyrose", "lw": 0, "zorder": 0}  # time intervals of the pushes
PUSH_COLOUR = "tab:red"
PUSH_ARROW_SCALE = 0.2 / 1000.0  # m of arrow per N in the frame and top views
PUSH_TOL = 1e-6  # N: rows with a smaller horizontal push are "no push"
CONTACT_MIN_HOLD = 0.05  # s: a contact shorter than this is a bounce, not a step
CONTACT_MIN_GAP = 0.02  # s: a lift-off shorter than this is chatter within one contact
FOOT_STYLE = {"left": {"facecolor": "0.8", "edgecolor": LIMB_COLOUR["left"]},
              "right": {"facecolor": "white", "edgecolor": LIMB_COLOUR["right"]}}
VELOCITY = {"vx": {"color": "black", "ls": "-"}, "vy": {"color": "tab:blue", "ls": "-"}}
TORSO = {"roll": {"color": "black", "ls": "-"}, "pitch": {"color": "tab:blue", "ls": "--"},
         "yaw": {"color": "tab:green", "ls": "-."}}
STEP_MEAN = {"marker": "o", "ms": 2.5, "mfc": "white", "mec": "tab:blue", "ls": "none", "mew": 0.8}
FRAMES_AROUND_PUSH = (("start", -0.2), ("mid", 0.0), ("end", 0.4), ("end", 0.9))  # (anchor, s after it) per frame
FRAME_SPACING = 0.55  # m between successive frames
GROUP_GAP = 0.25  # m of extra space between the frame groups of successive pushes
GROUPS_PER_PAGE = 3  # frame groups (pushes) that fill the page width; fewer make a narrower figure
DIRECTIONS = ["back", "back-right", "right", "front-right", "front", "front-left", "left", "back-left"]


@dataclass(frozen=True)
class Push:
    """One push on the base: world-frame horizontal force (N) held from ``start`` for ``duration`` s."""

    start: float
    duration: float
    force: tuple[float, float]

    @property
    def magnitude(self) -> float:
        return float(np.hypot(*self.force))

    @property
    def direction(self) -> str:
        """Where the push comes from: ``front`` for a force pointing to -x, ``left`` for one pointing to -y."""
        angle = np.degrees(np.arctan2(self.force[1], self.force[0]))  # where the force points, 0 = +x
        return DIRECTIONS[int(np.round(angle / 45.0)) % 8]  # points to +x: comes from the back

    @property
    def lateral(self) -> bool:
        return abs(self.force[1]) > abs(self.force[0])

    def label(self) -> str:
        return f"{self.magnitude:.0f} N from {self.direction}"


@dataclass(frozen=True)
class Footprint:
    """A touchdown: the sole centre (m), yaw (rad) and time (s) at the first row of a contact."""

    side: str
    t: float
    x: float
    y: float
    yaw: float
    initial: bool  # the contact was already there at the first row (not a touchdown seen)


def log_period(run: Run) -> float:
    """Seconds between trace rows: meta.json's log_period, else the median row spacing."""
    dt = run.meta.get("log_period")
    return float(dt) if dt else float(np.median(np.diff(run.t)))


def push_intervals(t: np.ndarray, push_xy: np.ndarray, dt: float) -> list[Push]:
    """The pushes in a trace: one ``Push`` per run of rows with a horizontal push.

    Each row holds the mean force over the log period (t - dt, t]. For a box-shaped push of force
    F from t_s to t_e the first row of a run is covered for a fraction a = |f_first| / |F| of its
    period, at its end, and the last row for b = |f_last| / |F|, at its start, so
    t_s = t_first - a dt and t_e = t_last - dt + b dt exactly; F is the row of largest magnitude
    (a push lasting at least two periods has at least one fully covered row). ``push_xy``: n x 2, N.
    """
    push_xy = np.asarray(push_xy, dtype=float)
    on = np.hypot(push_xy[:, 0], push_xy[:, 1]) > PUSH_TOL
    pushes = []
    for i0, i1 in _runs(on):
        f = push_xy[i0:i1]
        mag = np.hypot(f[:, 0], f[:, 1])
        F = f[int(np.argmax(mag))]
        a, b = mag[0] / mag.max(), mag[-1] / mag.max()
        start = t[i0] - a * dt
        end = t[i1 - 1] - dt + b * dt if i1 - i0 > 1 else t[i0]
        pushes.append(Push(float(start), float(end - start), (float(F[0]), float(F[1]))))
    return pushes


def touchdowns(trace: pd.DataFrame, dt: float) -> list[Footprint]:
    """Footprints of both soles, in time order: one per contact that holds at least CONTACT_MIN_HOLD s.

    A sole's contact flag (``lfoot_contact``/``rfoot_contact``) is cleaned first: lift-offs
    shorter than CONTACT_MIN_GAP s are filled (chatter at impact), then contacts shorter than
    CONTACT_MIN_HOLD s dropped (bounces). A touchdown is a 0 -> 1 edge of the cleaned flag; its
    footprint is the sole centre and yaw (``lfoot_x, lfoot_y, lfoot_yaw``) at that row. A contact
    present at the first row gives an ``initial`` footprint.
    """
    t = trace["t"].to_numpy()
    prints = []
    for side, s in zip(SIDES, ("l", "r")):
        runs = _runs(trace[f"{s}foot_contact"].to_numpy() > 0.5)
        runs = _fill_gaps(runs, int(round(CONTACT_MIN_GAP / dt)))
        runs = [(i0, i1) for i0, i1 in runs if i1 - i0 >= round(CONTACT_MIN_HOLD / dt)]
        for i0, _ in runs:
            row = trace.iloc[i0]
            prints.append(Footprint(side, float(t[i0]), float(row[f"{s}foot_x"]), float(row[f"{s}foot_y"]),
                                    float(row[f"{s}foot_yaw"]), i0 == 0))
    return sorted(prints, key=lambda p: (p.t, p.side))


def step_velocities(trace: pd.DataFrame, prints: list[Footprint]) -> tuple[np.ndarray, np.ndarray]:
    """Mean forward CoM velocity of each step (m/s) at the step's mid time (s).

    A step runs from one touchdown to the next (either foot, initial footprints excluded): its mean
    velocity is the CoM's x displacement over that time.
    """
    times = np.array(sorted({p.t for p in prints if not p.initial}))
    if len(times) < 2:
        return np.array([]), np.array([])
    com_x = np.interp(times, trace["t"].to_numpy(), trace["com_x"].to_numpy())
    return 0.5 * (times[1:] + times[:-1]), np.diff(com_x) / np.diff(times)


def _runs(flag: np.ndarray) -> list[tuple[int, int]]:
    """[i0, i1) index ranges where ``flag`` is true."""
    d = np.diff(np.concatenate([[0], flag.astype(int), [0]]))
    return list(zip(np.flatnonzero(d == 1), np.flatnonzero(d == -1)))


def _fill_gaps(runs: list[tuple[int, int]], max_gap: int) -> list[tuple[int, int]]:
    """Merge runs separated by at most ``max_gap`` rows."""
    merged: list[tuple[int, int]] = []
    for i0, i1 in runs:
        if merged and i0 - merged[-1][1] <= max_gap:
            merged[-1] = (merged[-1][0], i1)
        else:
            merged.append((i0, i1))
    return merged


def _pushes(run: Run) -> list[Push]:
    return push_intervals(run.t, np.column_stack([run.column("push_x"), run.column("push_y")]), log_period(run))


def _shade_pushes(ax, pushes: list[Push], label: bool) -> None:
    """Shade each push's interval; with ``label``, write "k: F N from D" above the axes."""
    for k, p in enumerate(pushes, 1):
        ax.axvspan(p.start, p.start + max(p.duration, 0.05), **PUSH_SHADE)
        if label:
            ax.text(p.start + p.duration / 2, 1.02, f"{k}: {p.magnitude:.0f} N\nfrom {p.direction}",
                    transform=ax.get_xaxis_transform(), ha="center", va="bottom", fontsize=6, color=PUSH_COLOUR)


def _sole_outline(p: Footprint, length: float, width: float) -> np.ndarray:
    """The 4 corners (x, y, m) of a flat sole of ``length`` x ``width`` m centred at p, turned by its yaw."""
    c, s = np.cos(p.yaw), np.sin(p.yaw)
    local = np.array([[-1, -1], [-1, 1], [1, 1], [1, -1]]) * [length / 2, width / 2]
    return local @ np.array([[c, s], [-s, c]]) + [p.x, p.y]


def draw_top_view(ax, run: Run, pushes: list[Push]) -> None:
    """Footprints (sole rectangles at each touchdown), the CoM path and the pushes (arrows at the CoM)."""
    robot = load_robot(run.model_ref())
    for p in touchdowns(run.trace, log_period(run)):
        foot = robot.feet[p.side]
        ax.add_patch(Polygon(_sole_outline(p, foot.length, foot.width), closed=True, lw=0.6, zorder=2,
                             ls="--" if p.initial else "-", **FOOT_STYLE[p.side]))
    ax.plot(run.column("com_x"), run.column("com_y"), color="black", lw=0.8, zorder=3)
    for k, p in enumerate(pushes, 1):
        i = nearest_rows(run.t, [p.start])[0]
        head = np.array([run.column("com_x")[i], run.column("com_y")[i]])
        tail = head - PUSH_ARROW_SCALE * np.array(p.force)
        ax.add_patch(FancyArrowPatch(tail, head, arrowstyle="-|>", mutation_scale=6, color=PUSH_COLOUR, lw=0.9,
                                     zorder=5))
        ax.text(*(tail - 0.04 * (head - tail) / np.linalg.norm(head - tail)), str(k), color=PUSH_COLOUR,
                ha="center", va="center", fontsize=6)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("$x$ [m]")
    ax.set_ylabel("$y$ [m]")


@styled
def fig11_push_walking(run_dir: Path, out_dir: Path, suffix: str = "") -> list[Path]:
    """figures/fig11_push_walking.png: (c) CoM velocities and torso angles with the pushes; top view."""
    run = read_run(run_dir)
    t = run.t
    pushes = _pushes(run)
    fig = new_figure(PAGE_WIDTH, 5.6)
    gs = fig.add_gridspec(3, 1, height_ratios=[1.0, 1.0, 1.35], hspace=0.28)
    ax_v = fig.add_subplot(gs[0])
    ax_a = fig.add_subplot(gs[1], sharex=ax_v)
    _shade_pushes(ax_v, pushes, label=True)
    _shade_pushes(ax_a, pushes, label=False)
    ax_v.plot(t, run.column("com_vx"), label=r"$\dot x_C$", **VELOCITY["vx"])
    ax_v.plot(t, run.column("com_vy"), label=r"$\dot y_C$", **VELOCITY["vy"])
    if np.isfinite(run.column("com_vx_des")).any():
        ax_v.plot(t, run.column("com_vx_des"), label=r"$\dot x_C$.d", **DESIRED)
    ax_v.axhline(0.0, color="0.6", lw=0.4, zorder=1)
    ax_v.set_ylabel("CoM velocity [m/s]")
    for name, style in TORSO.items():
        ax_a.plot(t, run.column(f"torso_{name}"), label=name, **style)
    ax_a.set_ylabel("torso angle [rad]")
    ax_a.set_xlabel("time [s]")
    for ax in (ax_v, ax_a):
        ax.legend(loc="center left", bbox_to_anchor=(1.0, 0.5), borderaxespad=0.4)
        ax.margins(x=0)
    ax_v.tick_params(labelbottom=False)
    ax_top = fig.add_subplot(gs[2])
    draw_top_view(ax_top, run, pushes)
    handles = [Polygon(np.zeros((3, 2)), lw=0.6, **FOOT_STYLE[s], label=f"{s} sole") for s in SIDES]
    handles += [Line2D([], [], color="black", lw=0.8, label="CoM path"),
                Line2D([], [], color=PUSH_COLOUR, marker=r"$\rightarrow$", ms=8, ls="none", label="push")]
    ax_top.legend(handles=handles, loc="center left", bbox_to_anchor=(1.0, 0.5), borderaxespad=0.4)
    fig.align_ylabels([ax_v, ax_a, ax_top])
    status_note(fig, run)
    return [save_png(fig, Path(out_dir) / f"fig11_push_walking{suffix}.png")]


@styled
def fig11_push_walking_frames(run_dir: Path, out_dir: Path, suffix: str = "") -> list[Path]:
    """figures/fig11_push_walking_frames.png: frames around each push, (a) side view for the front/back
    pushes, (b) front view for the lateral ones, the push force as a red arrow on the pelvis."""
    run = read_run(run_dir)
    pushes = _pushes(run)
    configured = run.meta.get("config", {}).get("scenario", {}).get("pushes")
    if not pushes and not (configured and run.meta.get("status") != "ok"):
        raise ReproError(f"{run.path / 'trace.csv'}: no push in push_x, push_y (a walking run with pushes?)")
    stick = StickFigure.load(run.model_ref())
    groups = {"side": [p for p in pushes if not p.lateral], "front": [p for p in pushes if p.lateral]}
    groups = {view: ps for view, ps in groups.items() if ps} or {"side": [None]}  # None: it fell before the first push
    n_frames = len(FRAMES_AROUND_PUSH)
    group_width = n_frames * FRAME_SPACING + GROUP_GAP
    n_groups = max(len(ps) for ps in groups.values())
    x0, x1 = -0.7, -0.45 + n_groups * group_width  # m: the view label and scale bar left of the first frame
    z0, z1 = -0.13, 1.72  # m, each row
    scale = PAGE_WIDTH / (x1 - x0 + max(0, GROUPS_PER_PAGE - n_groups) * group_width)  # in/m, in x and z alike
    fig = new_figure(scale * (x1 - x0), scale * len(groups) * (z1 - z0))
    number = {p: k for k, p in enumerate(pushes, 1)}
    for r, (view, ps) in enumerate(groups.items()):
        h = {"side": 0, "front": 1}[view]
        ax = fig.add_axes([0, 1 - (r + 1) / len(groups), 1, 1 / len(groups)])
        for g, p in enumerate(ps):
            if p is None:  # the frames before the fall, over the same 1.1 s span as a push's
                span = FRAMES_AROUND_PUSH[-1][1] - FRAMES_AROUND_PUSH[0][1] + 0.1
                times = list(np.linspace(run.t[-1] - span, run.t[-1], len(FRAMES_AROUND_PUSH)))
            else:
                anchor = {"start": p.start, "mid": p.start + p.duration / 2, "end": p.start + p.duration}
                times = [anchor[a] + dt for a, dt in FRAMES_AROUND_PUSH]
            rows = nearest_rows(run.t, np.clip(times, run.t[0], run.t[-1]))
            for k, i in enumerate(rows):
                row = run.trace.iloc[i]
                centre = k * FRAME_SPACING + g * group_width
                offset = centre - row[f"com_{'xy'[h]}"]
                stick.draw(ax, stick.positions(row), view=view, offset=offset)
                draw_balance_markers(ax, row, view=view, offset=offset)
                f = np.array([row["push_x"], row["push_y"]])
                if np.hypot(*f) > PUSH_TOL:
                    head = np.array([row[f"base_{'xy'[h]}"] + offset, row["base_z"]])
                    tail = head - [PUSH_ARROW_SCALE * f[h], 0.0]
                    ax.add_patch(FancyArrowPatch(tail, head, arrowstyle="-|>", mutation_scale=8, color=PUSH_COLOUR,
                                                 lw=1.4, zorder=9))
                ax.text(centre, -0.06, f"{row['t']:.2f} s", ha="center", va="top", fontsize=6)
            title = (f"push {number[p]}: {p.label()}" if p is not None
                     else f"fell at {run.t[-1]:.2f} s, before the first push (at {configured[0]['start']:g} s)")
            ax.text(g * group_width + (n_frames - 1) * FRAME_SPACING / 2, 1.70, title, ha="center", va="top",
                    color=PUSH_COLOUR)
        draw_ground(ax, x0 + 0.05, x1)
        ax.text(x0 + 0.02, 0.75, f"{'ab'[r]}) {view} view ({'xy'[h]} to the right)", rotation=90, ha="left",
                va="center")
        if r == 0:
            draw_scale_bar(ax, x0 + 0.2, 1.25)
        finish_frame_axes(ax, x0, x1, z0, z1)
    handles = marker_legend_handles() + [Line2D([], [], color=PUSH_COLOUR, marker=r"$\rightarrow$", ms=9, ls="none",
                                                label="push on the base")]
    frame_legend(fig, handles, 5)
    status_note(fig, run)
    return [save_png(fig, Path(out_dir) / f"fig11_push_walking{suffix}_frames.png")]


@styled
def fig12_speed_walking(run_dir: Path, out_dir: Path, suffix: str = "") -> list[Path]:
    """figures/fig12_speed_walking.png: forward CoM velocity against the desired one, the push shaded."""
    run = read_run(run_dir)
    t = run.t
    fig = new_figure(COLUMN_WIDTH, 2.1)
    ax = fig.add_subplot(1, 1, 1)
    _shade_pushes(ax, _pushes(run), label=True)
    ax.plot(t, run.column("com_vx"), label=r"$\dot x_C$", **ACTUAL)
    ax.plot(t, run.column("com_vx_des"), label=r"$\dot x_C$.d", **DESIRED)
    t_step, v_step = step_velocities(run.trace, touchdowns(run.trace, log_period(run)))
    ax.plot(t_step, v_step, label="step mean", **STEP_MEAN)
    ax.set_xlabel("time [s]")
    ax.set_ylabel(r"$\dot x_C$ [m/s]")
    ax.margins(x=0)
    ax.legend(loc="center left", bbox_to_anchor=(1.0, 0.5), borderaxespad=0.4)
    status_note(fig, run)
    return [save_png(fig, Path(out_dir) / f"fig12_speed_walking{suffix}.png")]


def figures_push_walking(run_dir: Path, out_dir: Path) -> list[Path]:
    """Both Fig. 11 figures (the figure of config push_walking)."""
    return fig11_push_walking_frames(run_dir, out_dir) + fig11_push_walking(run_dir, out_dir)


def figures_speed_walking(run_dir: Path, out_dir: Path) -> list[Path]:
    """Fig. 12 (the figure of config speed_walking)."""
    return fig12_speed_walking(run_dir, out_dir)


def figures_push_walking_printed(run_dir: Path, out_dir: Path) -> list[Path]:
    """Fig. 11 as printed (the figure of config push_walking_printed): the same two figures, named ``*_printed``."""
    return (fig11_push_walking_frames(run_dir, out_dir, suffix="_printed")
            + fig11_push_walking(run_dir, out_dir, suffix="_printed"))


def figures_speed_walking_printed(run_dir: Path, out_dir: Path) -> list[Path]:
    """Fig. 12 as printed (the figure of config speed_walking_printed), named ``fig12_speed_walking_printed.png``."""
    return fig12_speed_walking(run_dir, out_dir, suffix="_printed")


def figures_push_walking_stepping(run_dir: Path, out_dir: Path) -> list[Path]:
    """Fig. 11 with the stepping layer (config push_walking_stepping): the same two figures, named ``*_stepping``."""
    return (fig11_push_walking_frames(run_dir, out_dir, suffix="_stepping")
            + fig11_push_walking(run_dir, out_dir, suffix="_stepping"))


def figures_speed_walking_stepping(run_dir: Path, out_dir: Path) -> list[Path]:
    """Fig. 12 with the stepping layer (config speed_walking_stepping), named ``fig12_speed_walking_stepping.png``."""
    return fig12_speed_walking(run_dir, out_dir, suffix="_stepping")

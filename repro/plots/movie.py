"""Movies of a run (issue 26): an animated GIF of the robot from its trace, in real time.

``animate(run_dir, out)`` reads ``trace.csv`` and ``meta.json`` (shared/CONTRACT.md), poses the
model's URDF at each frame's trace row (``repro.plots.stick.StickFigure``: root pose and ``q_``
columns, forward kinematics only) and draws three panels on one 480 x 270 px canvas:

- **side** (x-z, seen from the robot's right) and **front** (y-z, seen from in front): the stick
  figure, the CoM and its ground projection (gCoM), the measured and desired ZMP on the ground,
  the support polygon's extent on the ground, the total ground reaction force ``grf_*`` as an
  arrow from the measured ZMP (the trace has no per-sole forces), the push ``push_*`` as an
  arrow ending at the pelvis, labelled with its magnitude;
- **top** (x-y, 0.47 m square on the CoM): both soles (dashed when lifted), the support polygon
  (convex hull of the corners of the soles in contact, filled), gCoM, both ZMPs and the push.

The side and front views follow the CoM's 1 s moving average (a fixed camera when it moves less
than 0.3 m, as in the squats); tick marks every 0.25 m on the ground show the camera moving.

Frame k shows the last trace row at or before t_0 + k / fps, for k = 0 .. floor(T fps), where
T = t_end - t_0 is the trace's span: ``frame_count(T, fps)`` frames of 1/fps s each, so the
movie plays in real time. GIF frame delays are whole centiseconds, so ``fps`` must divide 100
(25 fps: 4 cs a frame); browsers slow delays under 2 cs, so at most 50 fps.

Why GIF through Pillow, not MP4: Pillow is already pinned and writes GIFs itself, while MP4
needs an ffmpeg binary, and none can be fetched here except inside a registry wheel
(``imageio-ffmpeg``): a platform-specific binary dependency added for one output. A GIF also
shows inline in Markdown viewers (REPORT.md) with no player.

Size and determinism: artists are created once and updated in place on one Agg canvas; each
frame is mapped to the fixed ``PALETTE`` (no dithering, lines drawn without anti-aliasing so they
stay in it) and Pillow writes only the rectangle that changed since the previous frame, with the
unchanged pixels in it transparent (``optimize=True``). A GIF holds no time stamp, so the same
trace gives the same bytes.
"""
from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import matplotlib as mpl
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Circle, FancyArrowPatch, Polygon, Rectangle

from repro.errors import ReproError
from repro.model.kinematics import body_positions
from repro.model.robot import SIDES
from repro.plots.common import Run, read_run
from repro.plots.stick import BASE_POSE_COLUMNS, HEAD_BODIES, HEAD_RADIUS, StickFigure, foot_points, side_of
from repro.plots.walking import Push, log_period, push_intervals
from repro.traces import atomic_write

FPS = 25  # frames per second (real time: one frame per 1/FPS s of simulation)
MAX_BYTES = 5 * 2 ** 20  # a movie larger than this fails `repro reproduce-all` (issue 26)
WIDTH_PX, HEIGHT_PX, DPI = 480, 270, 100  # canvas, pixels and dots per inch
SCALE_PX = 135.0  # pixels per metre in the side and front views
TOP_SCALE_PX = 300.0  # pixels per metre in the top view (140 px: 0.47 m)
Z_RANGE = (-0.10, 1.75)  # m shown vertically in the side and front views
FORCE_SCALE = 0.3 / 1000.0  # m of arrow per N, for contact forces and pushes alike
PUSH_HOLD = 0.4  # s: a push's arrow stays at least this long (a 0.1 s push would last 2.5 frames), lighter after its end
FIXED_CAMERA_SPAN = 0.3  # m: a CoM that moves less than this (per axis) gets a fixed camera
CAMERA_WINDOW = 1.0  # s: otherwise the camera follows the CoM's moving average over this window
GROUND_TICK = 0.25  # m between the ground's tick marks (they show the camera moving)

# name: RGB. Every pixel of every frame is one of these (nearest, no dithering); few colours keep LZW codes short.
PALETTE = {
    "white": (255, 255, 255), "black": (0, 0, 0), "grey25": (64, 64, 64), "grey45": (115, 115, 115),
    "left": (140, 140, 140), "grey70": (179, 179, 179), "sole": (204, 204, 204), "grey90": (230, 230, 230),
    "com": (230, 0, 0), "darkred": (139, 0, 0), "zmp_des": (255, 200, 0), "zmp": (40, 180, 40),
    "darkgreen": (0, 100, 0), "grf": (31, 90, 200), "support": (190, 215, 245), "push": (200, 0, 200),
    "push_after": (235, 170, 235),
}
COLOUR = {k: tuple(c / 255 for c in v) for k, v in PALETTE.items()}
LIMB = {"right": COLOUR["black"], "centre": COLOUR["black"], "left": COLOUR["left"]}
ZORDER = {"left": 2, "centre": 3, "right": 4}
RC = {"font.family": "DejaVu Sans", "font.size": 7, "lines.antialiased": False, "patch.antialiased": False,
      "text.antialiased": True}
NEEDED = {"t": "frame times", "com_x": "CoM", "com_y": "CoM", "com_z": "CoM", "zmp_x": "measured ZMP",
          "zmp_y": "measured ZMP", "zmp_x_des": "desired ZMP", "zmp_y_des": "desired ZMP", "grf_x": "contact force",
          "grf_y": "contact force", "grf_z": "contact force", "push_x": "push", "push_y": "push",
          "lfoot_contact": "support polygon", "rfoot_contact": "support polygon"}


def frame_count(span: float, fps: int = FPS) -> int:
    """Frames of a movie of ``span`` s at ``fps``: one every 1/fps s from the first row to the last, both ends included."""
    return int(np.floor(span * fps + 1e-9)) + 1


def frame_rows(t: np.ndarray, fps: int = FPS) -> tuple[np.ndarray, np.ndarray]:
    """Frame times t_0 + k / fps (s) and, for each, the index of the last trace row at or before it."""
    times = t[0] + np.arange(frame_count(t[-1] - t[0], fps)) / fps
    rows = np.clip(np.searchsorted(t, times + 1e-9, side="right") - 1, 0, len(t) - 1)
    return times, rows


def check_fps(fps: int) -> None:
    if fps <= 0 or 100 % fps or fps > 50:
        raise ReproError(f"--fps {fps}: a GIF frame lasts whole centiseconds, so fps must divide 100 and be <= 50 "
                         "(valid: 1, 2, 4, 5, 10, 20, 25, 50)")


def check_columns(run: Run, stick: StickFigure) -> None:
    """Raise a one-line ReproError naming the trace file and the first column the movie needs but lacks."""
    needed = dict(NEEDED)
    needed.update({c: "robot pose" for c in BASE_POSE_COLUMNS + ["q_" + n for n in stick.robot.joint_names]})
    for col, what in needed.items():
        if col not in run.trace.columns:
            raise ReproError(f"{run.path / 'trace.csv'}: no column {col!r} (the movie draws the {what} from it)")


def camera(trace, rows: np.ndarray, axis: str, window: float = CAMERA_WINDOW) -> np.ndarray:
    """Camera centre (m, world ``axis``) per frame: fixed when the CoM moves little, else its moving average.

    The average is centred on the frame's row, over ``window`` s (0: the row's CoM itself), narrowed
    near the trace's ends so that it stays centred (the first frame is centred on the first row's CoM).
    """
    c = trace[f"com_{axis}"].to_numpy()
    c = np.where(np.isfinite(c), c, np.nan)
    lo, hi = np.nanmin(c), np.nanmax(c)
    if hi - lo < FIXED_CAMERA_SPAN:
        return np.full(len(rows), 0.5 * (lo + hi))
    t = trace["t"].to_numpy()
    cum = np.concatenate([[0.0], np.cumsum(np.nan_to_num(c, nan=0.0))])
    half = np.minimum.reduce([np.full(len(rows), window / 2), t[rows] - t[0], t[-1] - t[rows]])
    lo_i = np.searchsorted(t, t[rows] - half - 1e-9)
    hi_i = np.searchsorted(t, t[rows] + half + 1e-9, side="right")
    return (cum[hi_i] - cum[lo_i]) / np.maximum(hi_i - lo_i, 1)


def convex_hull(points: np.ndarray) -> np.ndarray:
    """Corners (k x 2) of the convex hull of 2-D points, counter-clockwise (Andrew's monotone chain)."""
    pts = sorted(map(tuple, np.asarray(points, dtype=float)))
    if len(pts) < 3:
        return np.array(pts)

    def turn(o, a, b) -> float:  # z of (a - o) x (b - o): > 0 for a left turn
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    def half(seq):
        out: list = []
        for p in seq:
            while len(out) >= 2 and turn(out[-2], out[-1], p) <= 0:
                out.pop()
            out.append(p)
        return out[:-1]

    return np.array(half(pts) + half(pts[::-1]))


class Scene:
    """The movie's figure: every artist made once, ``update`` moves them to one trace row."""

    def __init__(self, run: Run, stick: StickFigure, title: str):
        self.stick, self.run = stick, run
        self.fig = Figure(figsize=(WIDTH_PX / DPI, HEIGHT_PX / DPI), dpi=DPI, facecolor="white")
        self.canvas = FigureCanvasAgg(self.fig)
        H, top = HEIGHT_PX, HEIGHT_PX - 18  # px; a header strip of 18 px above the views
        self.views = {"side": self._axes(0, 0, 210, top, SCALE_PX), "front": self._axes(212, 0, 120, top, SCALE_PX),
                      "top": self._axes(336, 6, 140, 140, TOP_SCALE_PX)}
        self.clock = self.fig.text(4 / WIDTH_PX, 1 - 4 / H, "", ha="left", va="top", fontsize=8, weight="bold")
        self.fig.text(1 - 4 / WIDTH_PX, 1 - 4 / H, title, ha="right", va="top", color=COLOUR["grey25"])
        top = self.views["top"]
        top.add_patch(Rectangle((0, 0), 1, 1, transform=top.transAxes, facecolor="none", edgecolor=COLOUR["grey70"], lw=1))
        for name, ax in self.views.items():
            ax.text(0.02, 0.98 if name != "top" else 1.02, name, transform=ax.transAxes, ha="left",
                    va="top" if name != "top" else "bottom", color=COLOUR["grey45"])
        self._legend(336, 152)
        self.animated: list = [self.clock]
        self.a = {view: self._view_artists(view) for view in ("side", "front")}
        self.t_ = self._top_artists()
        self.background = None

    def _axes(self, x, y, w, h, scale):
        ax = self.fig.add_axes([x / WIDTH_PX, y / HEIGHT_PX, w / WIDTH_PX, h / HEIGHT_PX])
        ax.set_axis_off()
        ax.span = (w / scale, h / scale)  # m shown horizontally and vertically: equal scales by construction
        return ax

    def _legend(self, x, y):
        entries = [("com", "o", "CoM, gCoM"), ("zmp", "^", "ZMP"), ("zmp_des", "D", "desired ZMP"),
                   ("support", "s", "support polygon"), ("grf", r"$\uparrow$", "contact force"),
                   ("push", r"$\rightarrow$", "push")]
        for k, (colour, marker, label) in enumerate(entries):
            fy = (y + 88 - 15 * k) / HEIGHT_PX
            self.fig.add_artist(Line2D([(x + 6) / WIDTH_PX], [fy], marker=marker, ms=5, ls="none", color=COLOUR[colour],
                                       mec=COLOUR[colour], transform=self.fig.transFigure))
            self.fig.text((x + 14) / WIDTH_PX, fy, label, va="center", ha="left")

    def _line(self, ax, colour, **kw):
        (line,) = ax.plot([], [], color=COLOUR[colour] if isinstance(colour, str) else colour, **kw)
        return self._animate(line)

    def _animate(self, artist):
        """Mark ``artist`` as redrawn each frame (left out of the cached background)."""
        artist.set_animated(True)
        self.animated.append(artist)
        return artist

    def _arrow(self, ax, colour):
        arrow = FancyArrowPatch((0, 0), (0, 0), arrowstyle="-|>", mutation_scale=8, lw=1.5, color=COLOUR[colour],
                                zorder=8, shrinkA=0, shrinkB=0)
        ax.add_patch(arrow)
        return self._animate(arrow)

    def _view_artists(self, view):
        ax = self.views[view]
        a = {"ground": self._line(ax, "black", lw=1, zorder=1), "ticks": self._line(ax, "grey70", lw=1, zorder=1),
             "support": self._line(ax, "support", lw=4, zorder=1.5, solid_capstyle="butt"),
             "limbs": {s: self._line(ax, LIMB[s], lw=1.6, zorder=ZORDER[s], solid_capstyle="round") for s in LIMB},
             "torso": self._line(ax, "black", lw=3.2, zorder=ZORDER["centre"], solid_capstyle="round"),
             "feet": {s: Polygon(np.zeros((3, 2)), closed=True, facecolor=COLOUR["sole"], edgecolor=LIMB[s], lw=1,
                                 zorder=ZORDER[s] - 0.5) for s in SIDES},
             "head": Circle((0, 0), HEAD_RADIUS, facecolor="white", edgecolor="black", lw=1.2, zorder=ZORDER["centre"] + 1),
             "plumb": self._line(ax, "darkred", lw=0.8, ls=(0, (1, 2)), zorder=6),
             "zmp_des": self._line(ax, "zmp_des", marker="D", ms=6, mec=COLOUR["grey45"], ls="none", zorder=6),
             "zmp": self._line(ax, "zmp", marker="^", ms=5, mec=COLOUR["darkgreen"], ls="none", zorder=6.1),
             "gcom": self._line(ax, "com", marker="o", ms=3, ls="none", zorder=6.2),
             "com": self._line(ax, "com", marker="o", ms=6, mec=COLOUR["darkred"], ls="none", zorder=9),
             "grf": self._arrow(ax, "grf"), "push": self._arrow(ax, "push"),
             "push_label": self._animate(ax.text(0, 0, "", color=COLOUR["push"], ha="center", va="bottom", zorder=9,
                                                 clip_on=True))}
        for s in SIDES:
            ax.add_patch(self._animate(a["feet"][s]))
        ax.add_patch(self._animate(a["head"]))
        return a

    def _top_artists(self):
        ax = self.views["top"]
        a = {"support": Polygon(np.zeros((3, 2)), closed=True, facecolor=COLOUR["support"], edgecolor="none", zorder=1),
                "soles": {s: Polygon(np.zeros((4, 2)), closed=True, facecolor="none", edgecolor=LIMB[s], lw=1, zorder=2)
                          for s in SIDES},
                "zmp_des": self._line(ax, "zmp_des", marker="D", ms=6, mec=COLOUR["grey45"], ls="none", zorder=6),
                "zmp": self._line(ax, "zmp", marker="^", ms=5, mec=COLOUR["darkgreen"], ls="none", zorder=6.1),
                "gcom": self._line(ax, "com", marker="o", ms=5, mec=COLOUR["darkred"], ls="none", zorder=6.2),
                "push": self._arrow(ax, "push")}
        for patch in [a["support"], *a["soles"].values()]:
            ax.add_patch(self._animate(patch))
        return a

    def add_static(self, ground_x: tuple[float, float], ground_y: tuple[float, float]) -> None:
        """The ground line and its ticks over the whole run's extent (world x for side, y for front)."""
        for view, (lo, hi) in (("side", ground_x), ("front", ground_y)):
            lo, hi = lo - 2.0, hi + 2.0
            self.a[view]["ground"].set_data([lo, hi], [0, 0])
            ticks = np.arange(np.floor(lo / GROUND_TICK), np.ceil(hi / GROUND_TICK) + 1) * GROUND_TICK
            xs = np.column_stack([ticks, ticks, np.full_like(ticks, np.nan)]).ravel()
            zs = np.tile([0.0, -0.04, np.nan], len(ticks))
            self.a[view]["ticks"].set_data(xs, zs)
        self.canvas.draw()  # everything but the animated artists, once
        self.background = self.canvas.copy_from_bbox(self.fig.bbox)
        self.animated.sort(key=lambda a: (self.fig.axes.index(a.axes) if a.axes else -1, a.get_zorder()))

    def update(self, t: float, row, P: dict, centre, top_centre, push: tuple[Push, bool] | None) -> None:
        """Move every artist to trace ``row`` (column name: value) with body positions ``P``.

        ``centre``: world (x, y) (m) at the middle of the side (x) and front (y) views; ``top_centre``: of the top view.
        """
        self.clock.set_text(f"t = {t:5.2f} s")
        contact = [s for s, c in zip(SIDES, ("l", "r")) if row[f"{c}foot_contact"] > 0.5]
        corners = np.vstack([P[f"{s}_sole_corners"][:, :2] for s in contact]) if contact else np.zeros((0, 2))
        hull = convex_hull(corners) if len(corners) else corners
        for view, h in (("side", 0), ("front", 1)):
            self._update_view(view, h, row, P, centre[h], hull, push)
        self._update_top(row, P, top_centre, contact, hull, push)

    def _update_view(self, view, h, row, P, centre, hull, push):
        ax, a, axis = self.views[view], self.a[view], "xy"[h]
        w = ax.span[0]
        ax.set_xlim(centre - w / 2, centre + w / 2)
        ax.set_ylim(Z_RANGE[0], Z_RANGE[0] + ax.span[1])
        groups = {"left": [], "right": [], "centre": [], "torso": []}
        for p, c in self.stick.segments:
            key = "torso" if side_of(c) == "centre" and c.endswith("_tip") else side_of(c)
            groups[key] += [P[p][[h, 2]], P[c][[h, 2]], [np.nan, np.nan]]
        for key, pts in groups.items():
            line = a["torso"] if key == "torso" else a["limbs"][key]
            pts = np.array(pts) if pts else np.zeros((0, 2))
            line.set_data(pts[:, 0], pts[:, 1]) if len(pts) else line.set_data([], [])
        for s in SIDES:
            tri, _ = foot_points(P, s, view)
            a["feet"][s].set_xy(tri[:, [h, 2]])
        for name in HEAD_BODIES:
            if name + "_tip" in P:
                a["head"].set_center(tuple(P[name + "_tip"][[h, 2]]))
        com_h, com_z = row[f"com_{axis}"], row["com_z"]
        a["com"].set_data([com_h], [com_z])
        a["gcom"].set_data([com_h], [0.0])
        a["plumb"].set_data([com_h, com_h], [0.0, com_z])
        for k in ("zmp", "zmp_des"):
            v = row[f"zmp_{axis}" + ("_des" if k == "zmp_des" else "")]
            a[k].set_data(([v], [0.0]) if np.isfinite(v) else ([], []))
        a["support"].set_data(([hull[:, h].min(), hull[:, h].max()], [0.0, 0.0]) if len(hull) else ([], []))
        f_h, f_z = row[f"grf_{axis}"], row["grf_z"]
        base = row[f"zmp_{axis}"]
        if np.isfinite(base) and np.hypot(f_h, f_z) > 1.0:
            a["grf"].set_positions((base, 0.0), (base + FORCE_SCALE * f_h, FORCE_SCALE * f_z))
            a["grf"].set_visible(True)
        else:
            a["grf"].set_visible(False)
        self._push_arrow(a["push"], push, np.array([row[f"base_{axis}"], row["base_z"]]), h, a["push_label"])

    def _push_arrow(self, arrow, push, head, h, label=None):
        f = None if push is None else push[0].force[h]
        if f is None or abs(f) < 1.0:
            arrow.set_visible(False)
            if label is not None:
                label.set_text("")
            return
        p, acting = push
        tail = head.copy()
        tail[0] -= FORCE_SCALE * f
        arrow.set_positions(tuple(tail), tuple(head))
        arrow.set_color(COLOUR["push" if acting else "push_after"])
        arrow.set_visible(True)
        if label is not None:
            label.set_position((tail[0], tail[1] + 0.04))
            label.set_text(f"{p.magnitude:.0f} N")
            label.set_color(COLOUR["push" if acting else "push_after"])

    def _update_top(self, row, P, centre, contact, hull, push):
        ax, a = self.views["top"], self.t_
        w, hgt = ax.span
        ax.set_xlim(centre[0] - w / 2, centre[0] + w / 2)
        ax.set_ylim(centre[1] - hgt / 2, centre[1] + hgt / 2)
        for s in SIDES:
            a["soles"][s].set_xy(P[f"{s}_sole_corners"][:, :2])
            a["soles"][s].set_linestyle("-" if s in contact else (0, (2, 2)))  # a lifted sole dashed
        a["support"].set_visible(len(hull) >= 3)
        if len(hull) >= 3:
            a["support"].set_xy(hull)
        a["gcom"].set_data([row["com_x"]], [row["com_y"]])
        for k, suffix in (("zmp", ""), ("zmp_des", "_des")):
            x, y = row["zmp_x" + suffix], row["zmp_y" + suffix]
            a[k].set_data(([x], [y]) if np.isfinite(x) and np.isfinite(y) else ([], []))
        if push is None:
            a["push"].set_visible(False)
        else:
            head = np.array([row["base_x"], row["base_y"]])
            tail = head - FORCE_SCALE * np.array(push[0].force)
            a["push"].set_positions(tuple(tail), tuple(head))
            a["push"].set_color(COLOUR["push" if push[1] else "push_after"])
            a["push"].set_visible(True)

    def pixel(self, view: str, x: float, z: float) -> tuple[float, float]:
        """Image pixel (column, row from the top) of world point (x, z) in ``view``'s data coordinates (after ``update``)."""
        px, py = self.views[view].transData.transform((x, z))
        return float(px), float(HEIGHT_PX - py)

    def render(self):
        """The current frame as a Pillow image in ``PALETTE`` (mode P)."""
        from PIL import Image

        self.canvas.restore_region(self.background)
        for artist in self.animated:
            (artist.axes or self.fig).draw_artist(artist)
        rgb = Image.fromarray(np.asarray(self.canvas.buffer_rgba())[..., :3])
        return rgb.quantize(palette=palette_image(), dither=Image.Dither.NONE)


def palette_image():
    from PIL import Image

    img = Image.new("P", (1, 1))
    img.putpalette([v for rgb in PALETTE.values() for v in rgb])
    return img


def push_at(pushes: list[Push], t: float) -> tuple[Push, bool] | None:
    """The push shown at time t (s) and whether it is still acting (it is shown PUSH_HOLD s at least)."""
    for p in pushes:
        if p.start <= t < p.start + max(p.duration, PUSH_HOLD):
            return p, t < p.start + p.duration
    return None


@dataclass
class Movie:
    path: Path
    frames: int
    fps: int
    size_bytes: int
    render_s: float  # wall time of drawing and encoding, s


def animate(run_dir: Path, out: Path, fps: int = FPS, progress: Callable[[int, int], None] | None = None,
            name: str | None = None) -> Movie:
    """Write the GIF movie of the run in ``run_dir`` to ``out``; ``progress(done, total)`` after each frame.

    ``name``: the config name the run must have been made from (meta.json's ``config.name``), if given.
    Raises ReproError (one line naming the file and the field or column) on input that does not fit.
    """
    t0 = time.perf_counter()
    check_fps(fps)
    run = read_run(run_dir)
    ran = (run.meta.get("config") or {}).get("name")
    if name is not None and ran != name:
        raise ReproError(f"{Path(run_dir) / 'meta.json'}: config.name is {ran!r}, not {name!r}")
    stick = StickFigure.load(run.model_ref())
    check_columns(run, stick)
    trace = run.trace
    t = run.t
    times, rows = frame_rows(t, fps)
    side = np.column_stack([camera(trace, rows, "x"), camera(trace, rows, "y")])  # side and front views
    top = np.column_stack([camera(trace, rows, "x", 0.0), camera(trace, rows, "y", 0.0)])  # 0.47 m: on the CoM
    pushes = push_intervals(t, trace[["push_x", "push_y"]].to_numpy(float), log_period(run))
    meta = run.meta
    title = f"{(meta.get('config') or {}).get('name', Path(run_dir).name)}: {meta.get('status', '?')} at t = {t[-1]:g} s"
    with mpl.rc_context(RC):
        scene = Scene(run, stick, title)
        scene.add_static((np.nanmin(trace["com_x"]), np.nanmax(trace["com_x"])),
                         (np.nanmin(trace["com_y"]), np.nanmax(trace["com_y"])))
        columns = {c: trace[c].to_numpy(float) for c in trace.columns if not c.startswith(("dq_", "tau_"))}
        q_names = ["q_" + n for n in stick.robot.joint_names]
        frames = []
        for k, (tk, i) in enumerate(zip(times, rows)):
            row = {c: v[i] for c, v in columns.items()}
            P = body_positions(stick.robot, [row[c] for c in BASE_POSE_COLUMNS], [row[c] for c in q_names])
            scene.update(tk, row, P, side[k], top[k], push_at(pushes, tk))
            frames.append(scene.render())
            if progress is not None:
                progress(k + 1, len(rows))
    write_gif(frames, Path(out), fps)
    return Movie(Path(out), len(frames), fps, Path(out).stat().st_size, time.perf_counter() - t0)


def write_gif(frames: list, path: Path, fps: int) -> Path:
    """Write P-mode frames as a looping GIF, each shown 100 / fps cs, atomically."""
    palette = bytes(v for rgb in PALETTE.values() for v in rgb)

    def write(tmp: str) -> None:
        frames[0].save(tmp, format="GIF", save_all=True, append_images=frames[1:], duration=1000 // fps, loop=0,
                       optimize=True, palette=palette, disposal=1)

    atomic_write(path, write)
    return path


def progress_lines(log: Callable[[str], None], label: str, parts: int = 4) -> Callable[[int, int], None]:
    """A ``progress(done, total)`` that logs one plain line each time another 1/parts of the frames is done."""
    state = {"next": 1}

    def progress(done: int, total: int) -> None:
        if done * parts >= state["next"] * total:
            log(f"{label}: {done}/{total} frames")
            while done * parts >= state["next"] * total:
                state["next"] += 1

    return progress


def movie_summary(movie: Movie) -> str:
    """One line: where, frames, rate, size, time taken."""
    return (f"wrote {movie.path}: {movie.frames} frames at {movie.fps} fps ({(movie.frames - 1) / movie.fps:g} s), "
            f"{movie.size_bytes / 2 ** 20:.2f} MiB, rendered in {movie.render_s:.1f} s")

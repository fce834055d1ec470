"""Passivity figures: S, the supplied energy and D of one run; the walking's return map (repro.return_map)."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from repro.plots.common import COLUMN_WIDTH, PAGE_WIDTH, new_figure, save_png, styled


@styled
def passivity_figure(cert, path: Path, title: str = "") -> Path:
    """Top: storage S(t) - S(t_0) and the integral of the supply (J); bottom: D(t) with -tol(t) (J)."""
    s = cert.summary
    t, S, W, D = cert.t, cert.storage, cert.supply, cert.dissipation
    i0 = int(np.searchsorted(t, s["t0_s"] - 1e-9))
    fig = new_figure(COLUMN_WIDTH, 3.2)
    a, b = fig.subplots(2, 1, sharex=True)
    a.plot(t[i0:], S[i0:] - S[i0], label=r"$S(t) - S(t_0)$")
    a.plot(t[i0:], W[i0:], label=r"$\int$ supply")
    a.set_ylabel("J")
    a.legend(loc="best", frameon=False)
    b.plot(t[i0:], D[i0:], color="k", label=r"$D(t)$")
    tol = cert.tolerance if cert.tolerance is not None else np.zeros_like(t)
    b.plot(t[i0:], -tol[i0:], color="C3", lw=0.6, ls="--", label=r"$-$tol$(t)$")
    b.axvline(s["t_min_D_s"], color="0.6", lw=0.5)
    b.set_ylabel("D (J)")
    b.set_xlabel("t (s)")
    b.legend(loc="best", frameon=False)
    verdict = "passive" if s["passive"] else "not passive"
    a.set_title(f"{title}: {verdict}, min D = {s['min_D_J']:.3g} J at {s['t_min_D_s']:.2f} s, margin {s['margin_J']:.3g} J")
    return save_png(fig, Path(path))


@styled
def return_map_figure(tab, slopes, path: Path) -> Path:
    """Per gait: v_k+1 against v_k at the support exchanges (m/s), unpushed and after each push; and
    delta_k+1 against delta_k with the fitted slope and its interval."""
    gaits = list(dict.fromkeys(tab.gait))
    fig = new_figure(PAGE_WIDTH, 2.0 * len(gaits) + 0.4)
    axes = np.atleast_2d(fig.subplots(len(gaits), 2))
    by = {s.gait: s for s in slopes}
    for row, g in zip(axes, gaits):
        a, b = row
        for f, r in tab[tab.gait == g].groupby("push_N"):
            r = r.sort_values("k")
            lbl = "no push" if f == 0 else f"{f:+g} N"
            a.plot(r.v.to_numpy()[:-1], r.v.to_numpy()[1:], "o-", ms=2, lw=0.5, label=lbl)
            after = r[r.after_push]
            if f != 0 and len(after) > 2:
                b.plot(after.delta.to_numpy()[:-1], after.delta.to_numpy()[1:], "o", ms=2.5, label=lbl)
        lim = np.array(a.get_xlim())
        a.plot(lim, lim, color="0.6", lw=0.5)
        a.set_xlabel(r"$v_k$ (m/s)")
        a.set_ylabel(r"$v_{k+1}$ (m/s)")
        a.set_title(f"{g}: forward CoM speed at support exchanges")
        a.legend(frameon=False, fontsize=5)
        s = by[g]
        x = np.array(b.get_xlim())
        b.plot(x, s.slope * x, color="k", lw=0.8, label=f"slope {s.slope:.2f} [{s.lo:.2f}, {s.hi:.2f}]")
        b.plot(x, x, color="0.6", lw=0.5, ls="--", label="slope 1")
        b.set_xlabel(r"$\delta_k$ (m/s)")
        b.set_ylabel(r"$\delta_{k+1}$ (m/s)")
        b.set_title("deviation from the unpushed gait")
        b.legend(frameon=False, fontsize=5)
    return save_png(fig, Path(path))

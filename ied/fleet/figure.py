"""Figures of a fleet run in the manner of the paper's Figs. 11-14: a relay's current from
the capture, its active pickup, and the instants of its pickup, its neighbours' pickup
GOOSE, its trip GOOSE and its breaker opening, with the standard-inverse (IDMT) relay's trip
and breaker instants on the same time axis.

matplotlib draws it headless (Agg); it is the `plot` extra. Without it the report says so
and has no picture.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

from ied.grid.programme import SAME_INSTANT_S
from ied.protection.curves import curve
from ied.protection.timer import OperateTimer, first_operate_time


@dataclass(frozen=True, slots=True)
class Panel:
    """One relay's view, times in ms from fault inception."""

    relay: str
    currents: Sequence[tuple[float, float]]          # (ms, A) from the capture
    pickup_a: float | None                           # the StrVal it picked up on (IDMT's)
    events: Sequence[tuple[str, float]] = field(default_factory=tuple)  # (label, ms)
    idmt_trip_ms: float | None = None
    idmt_breaker_ms: float | None = None
    # the active group's StrVal over the run: (ms from which it holds, A), in time order;
    # empty: pickup_a throughout
    active_pickups: Sequence[tuple[float, float]] = field(default_factory=tuple)


SAME_INSTANT_MS = SAME_INSTANT_S * 1000


def idmt_trip_ms(currents: Sequence[tuple[float, float]], pickup_a: float,
                 time_multiplier: float, curve_name: str, until_ms: float | None) -> float | None:
    """When a standard-inverse relay with the same pickup and TMS would trip on this current:
    the samples up to `until_ms` (the breaker opening), the last one held after it, as if
    nothing had cleared the fault. None if it never picks up."""
    # a sample at the opening's instant was measured with the breaker still closed; the
    # tolerance keeps that so whether the times come from model steps or rounded logs
    profile = [(t / 1000, abs(a)) for t, a in currents
               if t >= -SAME_INSTANT_MS and (until_ms is None or t <= until_ms + SAME_INSTANT_MS)]
    if not profile:
        return None
    timer = OperateTimer(curve(curve_name), pickup_a, time_multiplier, reset_time=0.0)
    operated = first_operate_time(timer, profile)
    return None if operated is None or not math.isfinite(operated) else operated * 1000


def draw(panels: Sequence[Panel], title: str, png: Path, svg: Path | None = None) -> bool:
    """Write the figure; False when matplotlib is not installed."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib.ticker import MaxNLocator
    except ImportError:
        return False
    fig, axes = plt.subplots(len(panels), 1, figsize=(9, 3.4 * len(panels)), squeeze=False,
                             sharex=True)
    styles = {"IDMT": ("tab:purple", "-."), "neighbour": ("tab:green", ":"),  # first match
              "breaker": ("black", "-"), "trip": ("tab:red", "-"),
              "pickup": ("tab:orange", "--")}
    for ax, panel in zip(axes[:, 0], panels, strict=True):
        if panel.currents:
            ax.plot([t for t, _ in panel.currents], [a for _, a in panel.currents],
                    color="tab:blue", lw=1.4, label=f"{panel.relay} current (SV)")
        if len(panel.active_pickups) > 1 and panel.currents:
            steps = [*panel.active_pickups, (panel.currents[-1][0], panel.active_pickups[-1][1])]
            ax.step([t for t, _ in steps], [a for _, a in steps], where="post",
                    color="tab:gray", ls="--", lw=1, label="active pickup: "
                    + " -> ".join(f"{a:g} A" for _, a in panel.active_pickups))
        elif panel.pickup_a is not None:
            ax.axhline(panel.pickup_a, color="tab:gray", ls="--", lw=1,
                       label=f"pickup {panel.pickup_a:g} A")
        events = list(panel.events)
        if panel.idmt_trip_ms is not None:
            events.append(("IDMT trip", panel.idmt_trip_ms))
        if panel.idmt_breaker_ms is not None:
            events.append(("IDMT breaker open", panel.idmt_breaker_ms))
        # An instant past the captured current (a slow IDMT trip) is named, not drawn: drawn,
        # it would squeeze the run into a corner of the axis.
        end = max((t for t, _ in panel.currents), default=math.inf)
        for label, at in events:
            kind = next((k for k in styles if k in label), "trip")
            colour, style = styles[kind]
            if at > end:
                ax.plot([], [], color=colour, ls=style, lw=1.2,
                        label=f"{label}: {at:.1f} ms (after the plot)")
            else:
                ax.axvline(at, color=colour, ls=style, lw=1.2, label=f"{label}: {at:.1f} ms")
        ax.set_ylabel("current (A)")
        ax.set_title(panel.relay, loc="left", fontsize=10)
        ax.yaxis.set_major_locator(MaxNLocator(nbins=6, steps=[1, 2, 2.5, 5, 10]))
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper right", fontsize=7, framealpha=0.9)
    axes[-1, 0].set_xlabel("time from fault inception (ms, model clock)")
    axes[-1, 0].xaxis.set_major_locator(MaxNLocator(nbins=10, steps=[1, 2, 2.5, 5, 10]))
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    if svg is not None:
        fig.savefig(svg)
    plt.close(fig)
    return True

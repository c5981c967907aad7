"""One benchmark figure: our number, the reference it is compared with (measured in the same
run), the ratio and whether the target is met; and the two ways `ied bench` prints them."""

from __future__ import annotations

import statistics
import timeit
from collections.abc import Callable
from dataclasses import asdict, dataclass


@dataclass(frozen=True)
class Figure:
    name: str
    value: float | None          # ours; None when the part could not run (see detail)
    unit: str
    reference: str = ""          # what it is compared with, measured in the same run
    reference_value: float | None = None
    ratio: float | None = None   # reference/ours for times, ours/reference for latency
    target: str = ""             # e.g. ">= 10x faster"
    met: bool | None = None      # None: no target, or not measurable here
    detail: str = ""             # how it was measured, minima, overheads, why it was skipped

    def as_json(self) -> dict[str, object]:
        return asdict(self)


@dataclass(frozen=True)
class Timing:
    """Per-call time of a function in microseconds over several timeit repeats."""

    median_us: float
    min_us: float
    calls: int  # per repeat
    repeats: int

    def text(self) -> str:
        return (f"median {self.median_us:.3f} us, min {self.min_us:.3f} us "
                f"({self.repeats} repeats of {self.calls} calls)")


def _calibrated(func: Callable[[], object], budget: float) -> tuple[timeit.Timer, int]:
    """A timer and the number of calls that fill about `budget` seconds (at least 10)."""
    timer = timeit.Timer(func)
    probe = timer.timeit(10) / 10
    return timer, max(10, int(budget / max(probe, 1e-9)))


def _timing(runs: list[float], number: int) -> Timing:
    per_call = [t / number * 1e6 for t in runs]
    return Timing(statistics.median(per_call), min(per_call), number, len(runs))


def time_call(func: Callable[[], object], budget: float, repeat: int) -> Timing:
    """timeit with repeats: each repeat runs as many calls as fit about `budget` seconds."""
    timer, number = _calibrated(func, budget)
    return _timing(timer.repeat(repeat=repeat, number=number), number)


def time_pair(first: Callable[[], object], second: Callable[[], object], budget: float,
              repeat: int) -> tuple[Timing, Timing]:
    """Two functions timed like time_call, their repeats alternating, so that a change of
    machine load during the measurement hits both alike."""
    (timer_a, number_a), (timer_b, number_b) = _calibrated(first, budget), _calibrated(
        second, budget)
    runs_a, runs_b = [], []
    for _ in range(repeat):
        runs_a.append(timer_a.timeit(number_a))
        runs_b.append(timer_b.timeit(number_b))
    return _timing(runs_a, number_a), _timing(runs_b, number_b)


def speedup(name: str, ours: Timing, reference: str, theirs: Timing, target: float) -> Figure:
    """Ours against a slower reference, on medians: met when reference/ours >= target."""
    ratio = theirs.median_us / ours.median_us
    return Figure(
        name=name, value=ours.median_us, unit="us/frame", reference=reference,
        reference_value=theirs.median_us, ratio=ratio, target=f">= {target:g}x faster",
        met=ratio >= target,
        detail=f"ours {ours.text()}; reference {theirs.text()}",
    )


def _amount(value: float, unit: str) -> str:
    """Microseconds to the nanosecond, factors to the hundredth, counts (frames/s, KiB)
    whole."""
    if unit.startswith("us"):
        return f"{value:,.3f} {unit}"
    return f"{value:,.2f} {unit}" if unit in ("x", "cores") else f"{value:,.0f} {unit}"


def render_text(figures: list[Figure]) -> str:
    lines = []
    for f in figures:
        value = "n/a" if f.value is None else _amount(f.value, f.unit)
        line = f"{f.name}: {value}"
        if f.reference_value is not None:
            line += f" | {f.reference}: {_amount(f.reference_value, f.unit)}"
        elif f.reference:
            line += f" | {f.reference}"
        if f.ratio is not None:
            line += f" | ratio {f.ratio:.2f}"
        if f.target:
            verdict = {True: "MET", False: "NOT MET", None: "not measured"}[f.met]
            line += f" | target {f.target}: {verdict}"
        lines.append(line)
        if f.detail:
            lines.append(f"    {f.detail}")
    return "\n".join(lines)

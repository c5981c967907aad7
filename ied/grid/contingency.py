"""Minimum fault currents per relay and grid condition, in the shape of Table III.

For relay Rij the fault is placed at the end of its primary zone: the far end of its own
line (at bus j, still on the line side of Rji's breaker). The paper's Fig. 4 draws the
primary zone as the relay's line with a small overlap; the far end of the line is where
the current is smallest. The value is the peak of the relay's forward current (larger of
the two pole currents) from inception until the breakers would have interrupted it
(t_TR + t_CBop + t_Arc of eq. (1), 24 ms): "the minimum fault current is the fault current
peak value". Rows are line outages (plus "none"), columns source outages (plus "none"),
so each cell is a single or a double contingency; the relay's own line out is N/D.
Beside each value the table keeps the relay's forward load current in that condition before
the fault (the floor of the pickup rule, "twice the nominal line load"; negative where the
load flows out of the line at the relay, which a relay picking up on forward current only
never sees as load to stay above): a cell whose fault
current is not well above it is a condition in which the relay has no infeed.

Two more currents come from clearing runs, one per line and source column: a mid-line
fault on the line, cleared by both its breakers `CLEARING_S` after inception.
- `recovery_a`, per line-out row: the relay's peak forward current over `RECOVERY_WINDOW_S`
  after that line's fault was cleared. It is the load the relay must not pick up on in the
  post-clearing condition: while the PV converters ride out their undervoltage block and
  restart ramp, S1 carries the grid's load, several times its steady share.
- `through_a`, in the "none" row: the relay's peak forward current while a fault on a
  remote line (neither its own nor one leaving its remote bus) was on. Rule 3 would trip a
  relay that picked up on it, since no neighbour pair sees that fault.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ied.grid.faults import Fault, FaultKind
from ied.grid.model import GridModel
from ied.grid.topology import Grid

NONE = "none"
_Result = tuple[list[float], list[float]]
MapFn = Callable[[Callable[["_Condition"], _Result], Iterable["_Condition"]], Iterator[_Result]]
BREAKING_TIME_KEYS = ("t_trip_relay", "t_cb_operation", "t_arc_extinction")
RECOVERY_WINDOW_S = 0.4     # after clearing: the PV block (100 ms) and restart ramp (100 ms)
CLEARING_SAMPLES_PER_S = 4800  # the densest rate a relay samples at
CLEARING_FAULT_PCT = 50.0   # the cleared fault sits mid-line, as in the paper's cases
CLEARING_S = 0.045          # inception to both breakers open: the slowest rule-1 trip seen
#                             (about 20 ms, a far end's rise plus the window) + 24 ms breaking


@dataclass(frozen=True, slots=True)
class FaultCurrentTable:
    relay: str
    rows: tuple[str, ...]      # line out: "none", then every line
    columns: tuple[str, ...]   # source out: "none", then every source
    values: NDArray[np.float64]  # (rows, columns) peak amperes; NaN = N/D
    load_a: NDArray[np.float64]  # (rows, columns) prefault forward current (larger pole),
    #                            negative when the load flows in reverse; NaN = N/D
    recovery_a: NDArray[np.float64]  # (rows, columns) peak forward current after the row's
    #                                  line was cleared of a fault; NaN = N/D or row "none"
    through_a: NDArray[np.float64]   # (rows, columns) peak forward current for remote faults;
    #                                  filled in the "none" row only, NaN elsewhere

    def value(self, row: str, column: str) -> float | None:
        v = float(self.values[self.rows.index(row), self.columns.index(column)])
        return None if np.isnan(v) else v

    def minimum(self) -> float:
        """The traditional single setting: the smallest value in the table."""
        return float(np.nanmin(self.values))


def breaking_time_s(grid: Grid) -> float:
    """From fault inception to interruption: t_TR + t_CBop + t_Arc (eq. (1) less t_reset)."""
    return sum(grid.coordination_ms[k] for k in BREAKING_TIME_KEYS) / 1e3


def zone_end_fault(grid: Grid, relay: str, kind: FaultKind = FaultKind.POLE_POLE,
                   resistance_ohm: float = 0.0, pole: str = "+") -> Fault:
    """The fault at the far end of the relay's line."""
    r = grid.relay(relay)
    return Fault(kind, r.line, 100.0 if r.at_from_end else 0.0, resistance_ohm, pole)


def peak_forward_currents(model: GridModel, faults: Sequence[Fault], relays: Sequence[str],
                          window_s: float) -> NDArray[np.float64]:
    """Peak forward current (larger pole) relay k sees for fault k, each applied now to a
    what-if copy of the model, over the window."""
    batch = model.what_if(faults, relays)
    peak = np.full(len(faults), -np.inf)
    for _ in range(round(window_s / model.dt)):
        np.maximum(peak, batch.step().max(axis=1), out=peak)
    return peak


def fault_current_tables(grid: Grid, relays: Iterable[str] | None = None, *,
                         kind: FaultKind = FaultKind.POLE_POLE, resistance_ohm: float = 0.0,
                         window_s: float | None = None,
                         rows: Sequence[str] | None = None,
                         columns: Sequence[str] | None = None,
                         map_fn: MapFn = map) -> dict[str, FaultCurrentTable]:
    """Sweep the contingencies for each relay (all 40 by default).

    `rows` / `columns` narrow the sweep to some line / source outages ("none" included).
    Each grid condition is brought to its steady state once; the relays' faults then run
    side by side from it. Conditions are independent: pass an executor's `map` as
    `map_fn` to spread them over processes.
    """
    names = tuple(relays) if relays is not None else tuple(r.name for r in grid.relays)
    row_names = tuple(rows) if rows is not None else (NONE, *(ln.name for ln in grid.lines))
    col_names = tuple(columns) if columns is not None else (NONE,
                                                            *(s.name for s in grid.sources))
    window = breaking_time_s(grid) if window_s is None else window_s
    tasks = [_Condition(grid, line_out, source_out, names, kind, resistance_ohm, window)
             for line_out in row_names for source_out in col_names]
    found = np.array(list(map_fn(_condition_peaks, tasks))).reshape(
        len(row_names), len(col_names), 2, len(names))
    runs = [_Clearing(grid, line, source_out, kind, resistance_ohm)
            for line in (ln.name for ln in grid.lines) for source_out in col_names]
    cleared = dict(zip(((r.line, r.source_out) for r in runs),
                       map_fn(_clearing_peaks, runs), strict=True))
    relay_index = {r.name: k for k, r in enumerate(grid.relays)}
    tables = {}
    for k, name in enumerate(names):
        recovery = np.full(found.shape[:2], np.nan)
        through = np.full(found.shape[:2], np.nan)
        remote = remote_lines(grid, name)
        at = relay_index[name]
        for j, column in enumerate(col_names):
            for i, row in enumerate(row_names):
                if row != NONE and np.isfinite(found[i, j, 0, k]):
                    recovery[i, j] = cleared[row, column][1][at]
            if NONE in row_names and remote:
                through[row_names.index(NONE), j] = max(cleared[line, column][0][at]
                                                        for line in remote)
        tables[name] = FaultCurrentTable(name, row_names, col_names, found[:, :, 0, k],
                                         found[:, :, 1, k], recovery, through)
    return tables


def remote_lines(grid: Grid, relay: str) -> tuple[str, ...]:
    """Lines neither the relay's own nor leaving its remote bus: no neighbour pair of the
    relay sees a fault on them."""
    r = grid.relay(relay)
    return tuple(ln.name for ln in grid.lines
                 if ln.name != r.line and r.remote_bus not in (ln.from_bus, ln.to_bus))


@dataclass(frozen=True, slots=True)
class _Condition:
    grid: Grid
    line_out: str
    source_out: str
    relays: tuple[str, ...]
    kind: FaultKind
    resistance_ohm: float
    window_s: float


def _condition_peaks(task: _Condition) -> _Result:
    """Per relay, under one condition: the peak forward current for its zone-end fault,
    and its load current before the fault."""
    grid = task.grid
    model = GridModel(grid, line_outages=() if task.line_out == NONE else (task.line_out,),
                      source_outages=() if task.source_out == NONE else (task.source_out,))
    live = [name for name in task.relays if grid.relay(name).line != task.line_out]
    peaks = dict.fromkeys(task.relays, float("nan"))
    loads = dict.fromkeys(task.relays, float("nan"))
    if live:
        prefault = model.sample().relay_currents.max(axis=1)
        loads.update((name, float(prefault[model.relay_names.index(name)])) for name in live)
        faults = [zone_end_fault(grid, name, task.kind, task.resistance_ohm) for name in live]
        found = peak_forward_currents(model, faults, live, task.window_s)
        peaks.update(zip(live, found.tolist(), strict=True))
    return [peaks[n] for n in task.relays], [loads[n] for n in task.relays]


@dataclass(frozen=True, slots=True)
class _Clearing:
    grid: Grid
    line: str
    source_out: str
    kind: FaultKind
    resistance_ohm: float


def _clearing_peaks(task: _Clearing) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    return clearing_peaks(task.grid, task.line, task.source_out, task.kind,
                          task.resistance_ohm)


def clearing_peaks(grid: Grid, line: str, source_out: str = NONE,
                   kind: FaultKind = FaultKind.POLE_POLE, resistance_ohm: float = 0.0,
                   clearing_s: float = CLEARING_S, window_s: float = RECOVERY_WINDOW_S
                   ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Per relay (grid order): the peak forward current while a mid-line fault on `line` is
    on, and over `window_s` after both its breakers opened `clearing_s` after inception."""
    model = GridModel(grid, source_outages=() if source_out == NONE else (source_out,))
    steps = model.steps_per_sample(CLEARING_SAMPLES_PER_S)
    model.apply_fault(Fault(kind, line, CLEARING_FAULT_PCT, resistance_ohm))
    opens = model.time_s + clearing_s
    during = np.full(len(model.relay_names), -np.inf)
    while model.time_s < opens - 1e-12:
        np.maximum(during, model.advance(steps).relay_current, out=during)
    for breaker in model.line_breakers(line):
        model.open_breaker(breaker)
    after = np.full(len(model.relay_names), -np.inf)
    while model.time_s < opens + window_s - 1e-12:
        np.maximum(after, model.advance(steps).relay_current, out=after)
    return during, after


def paper_table(tables: Mapping[str, Any], relay: str = "R12") -> FaultCurrentTable:
    """The paper's Table III from configs/paper_tables.yaml (`R12_min_fault_current_a`)."""
    spec = tables[f"{relay}_min_fault_current_a"]
    rows = tuple(spec["rows"])
    values = np.array([[np.nan if v is None else float(v) for v in spec["rows"][r]]
                       for r in rows])
    unknown = np.full(values.shape, np.nan)  # the paper gives no loads
    return FaultCurrentTable(relay, rows, tuple(spec["columns"]), values, unknown, unknown,
                             unknown)


def format_comparison(model: FaultCurrentTable, paper: FaultCurrentTable) -> str:
    """Model beside paper, cell by cell ("model / paper"), over the rows both have.

    The numbers are not expected to agree: the paper's converters are thyristor bridges
    with their own protection, the model's are averaged current-limited converters.
    """
    columns = [c for c in paper.columns if c in model.columns]
    rows = [r for r in paper.rows if r in model.rows]
    width = 15
    lines = [f"{model.relay} minimum fault current (A, peak): model / paper (Table III)",
             "line out".ljust(8) + "".join(c.rjust(width) for c in columns)]
    for row in rows:
        cells = []
        for col in columns:
            m, p = model.value(row, col), paper.value(row, col)
            cells.append(f"{_cell(m)} / {_cell(p)}".rjust(width))
        lines.append(row.ljust(8) + "".join(cells))
    ratios = model.values[[model.rows.index(r) for r in rows]][
        :, [model.columns.index(c) for c in columns]] / paper.values[
        [paper.rows.index(r) for r in rows]][:, [paper.columns.index(c) for c in columns]]
    finite = ratios[np.isfinite(ratios)]
    if finite.size:
        lines.append(f"model / paper: median {np.median(finite):.2f}, "
                     f"range {finite.min():.2f} .. {finite.max():.2f} over {finite.size} cells")
    lines.append(f"smallest: model {model.minimum():.1f} A, paper {paper.minimum():.1f} A")
    return "\n".join(lines)


def _cell(value: float | None) -> str:
    return "N/D" if value is None else f"{value:.0f}"

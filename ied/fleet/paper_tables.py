"""The paper's Tables IV and V as cells to replay on the fleet, and the report that lays
them out as the paper does, ours beside theirs.

A cell is a fault line (a row: L12, L23, L24, L25) x a source outage (a column: none, S1,
S2, S3, S6, S8) x the case: adjacent relays operate correctly (Table IV), or the adjacent
relay fails (Table V). The paper watches R12 at bus B1; its adjacent relays are those at the
far end of L12, bus B2. In Table V the failed relay is the faulted line's relay at B2 (R23
for L23; for L12, which the paper did not study, R21), silenced for the whole run.

What each cell should do, from the scheme's rules:
- Table IV: exactly the faulted line's two breakers open. R12 trips on L12 (rule 1) and
  leaves the trip to the downstream relays on L23-L25 (the paper's N/D).
- Table V: the failed relay's breaker stays closed, so every other infeed of bus B2 must be
  opened: the faulted line's far end, and the far end of each other line at B2 (R12 among
  them, by rule 3: its downstream neighbour is silent). No breaker outside that set opens.
  A source at B2 (S2) still feeds the fault through the failed relay's closed breaker; no
  relay can open that, so "cleared" then says no.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from ied.grid.topology import Grid

WATCHED = "R12"
ROWS = ("L12", "L23", "L24", "L25")
TABLES = {"IV": "correct_adjacent_operation", "V": "adjacent_relay_failure"}
CASES = {"IV": "adjacent relays operate correctly", "V": "adjacent relay fails"}
FAULTS = {"pole-pole": {"type": "pole_pole"}, "pole-ground": {"type": "pole_ground", "pole": "+"}}
INCEPTION_MS = 100
DURATION_MS = {"IV": 250, "V": 500}  # Table V waits for remote backup, one infeed after another


@dataclass(frozen=True, slots=True)
class Cell:
    table: str    # "IV" or "V"
    line: str     # the faulted line, mid-line
    outage: str   # "none" or the source that is out
    fault: str    # "pole-pole" or "pole-ground"

    @property
    def slug(self) -> str:
        return f"{self.table}-{self.line}-{self.outage}-{self.fault}"

    @property
    def case(self) -> str:
        return CASES[self.table]


def cells(tables: Sequence[str], columns: Sequence[str], fault: str,
          lines: Sequence[str] = ROWS) -> list[Cell]:
    return [Cell(table, line, outage, fault)
            for table in tables for line in lines for outage in columns]


def bus_of_adjacent(grid: Grid) -> str:
    """The bus whose relays are R12's adjacent relays: the far end of its line."""
    return next(r.remote_bus for r in grid.relays if r.name == WATCHED)


def neighbourhood(grid: Grid) -> list[str]:
    """R12 and the relays at both ends of every line at its far bus: the paper's view."""
    bus = bus_of_adjacent(grid)
    lines = {ln.name for ln in grid.lines if bus in (ln.from_bus, ln.to_bus)}
    return sorted(r.name for r in grid.relays if r.line in lines)


def failed_relay(cell: Cell, grid: Grid) -> str | None:
    """Table V's silenced relay: the faulted line's relay at R12's far bus."""
    if cell.table != "V":
        return None
    bus = bus_of_adjacent(grid)
    return next(r.name for r in grid.relays if r.line == cell.line and r.bus == bus)


def expected_breakers(cell: Cell, grid: Grid, fleet: Sequence[str]) -> frozenset[str]:
    """The breakers the scheme should open for this cell, among the relays that run."""
    ends = {r.name for r in grid.relays if r.line == cell.line}
    failed = failed_relay(cell, grid)
    if failed is None:
        return frozenset(ends)
    bus = bus_of_adjacent(grid)
    infeeds = {r.name for r in grid.relays if r.remote_bus == bus}  # far ends of B2's lines
    return frozenset((ends | infeeds) - {failed}) & frozenset(fleet)


def scenario(cell: Cell, grid: Grid) -> dict[str, Any]:
    """The cell as an `ied fleet` scenario (configs/scenarios/*.yaml's format)."""
    failed = failed_relay(cell, grid)
    spec: dict[str, Any] = {
        "name": f"Table {cell.table}, {cell.fault} fault on {cell.line} at 50 %, "
                + ("no outage" if cell.outage == "none" else f"{cell.outage} out")
                + (f", {failed} silent" if failed else ""),
        "duration_ms": DURATION_MS[cell.table],
        "fault": {**FAULTS[cell.fault], "line": cell.line, "position_pct": 50,
                  "resistance_ohm": 0.01, "inception_ms": INCEPTION_MS},
    }
    if cell.outage != "none":
        spec["outages"] = {"sources": [cell.outage]}
    if failed:
        spec["silenced_relays"] = [failed]
    return spec


def paper_values(cell: Cell, times: Mapping[str, Any]) -> tuple[float | None, float | None]:
    """The paper's (proposed, standard inverse) ms for this cell: None where it gives N/D,
    and for pole-ground faults, which its tables do not cover."""
    if cell.fault != "pole-pole":
        return None, None
    value = times[TABLES[cell.table]][cell.line][list(times["columns"]).index(cell.outage)]
    return (None, None) if value is None else (float(value[0]), float(value[1]))


def judge(cell: Cell, result: Mapping[str, Any], expected: frozenset[str],
          paper_ms: float | None) -> tuple[bool, str]:
    """Whether the cell did what the scheme should, and why not. A standard-inverse relay
    that never operates on the current (si_ms None) is slower than any trip."""
    opened = frozenset(result["breakers_open"])
    r12_ms, si_ms = result["r12_ms"], result["si_ms"]
    if cell.table == "IV" and opened != expected:
        return False, "breakers other than the faulted line's two"
    if cell.table == "V" and not opened <= expected:
        return False, f"breakers outside {', '.join(sorted(expected))}"
    if cell.table == "IV" and cell.line != "L12":
        return (r12_ms is None, "R12 tripped for a downstream fault" if r12_ms is not None
                else "")
    if paper_ms is None and cell.table == "V":
        return True, ""  # not studied by the paper: shown, not judged
    if r12_ms is None:
        peak, pickup = result.get("r12_peak_a"), result.get("r12_pickup_a")
        if peak is None or pickup is None:
            return False, "R12 did not trip"
        return False, (f"R12 did not trip: its current peaked at {peak:.0f} A against its "
                       f"pickup of {pickup:.0f} A"
                       + (" (no infeed through R12 in this model)" if peak < pickup else ""))
    if si_ms is not None and r12_ms >= si_ms:
        return False, "R12 not faster than standard inverse on the same current"
    return True, ""


def slug(result: Mapping[str, Any]) -> str:
    return Cell(result["table"], result["line"], result["outage"], result["fault"]).slug


def fmt_ms(value: float | None) -> str:
    return "-" if value is None else f"{value:.2f}"


def _cell_text(result: Mapping[str, Any]) -> str:
    si = "never" if result["si_ms"] is None else fmt_ms(result["si_ms"])
    ours = (f"{fmt_ms(result['r12_ms'])} (SI {si}), rule {result['rule']}"
            if result["r12_ms"] is not None else "no trip")
    theirs = ("N/D" if result["paper_ms"] is None else
              f"{fmt_ms(result['paper_ms'])} (SI {fmt_ms(result['paper_si_ms'])})")
    mark = "" if result["as_expected"] else " **NO**"
    return f"{ours} / paper {theirs}{mark}"


def report(results: Sequence[Mapping[str, Any]], columns: Sequence[str], fleet: str) -> str:
    """Markdown: each table laid out as the paper's (rows: faulted line; columns: outage),
    every cell "ours (standard inverse), rule / the paper's", then the breakers per cell."""
    good = sum(bool(r["as_expected"]) for r in results)
    lines = [
        "# The paper's Tables IV and V, replayed live", "",
        f"**{good} of {len(results)} cells as the scheme should behave.**", "",
        f"Fleet: {fleet}. R12's operate time is from fault inception to its first trip GOOSE "
        "in the capture, on the model clock (the merging units' sample counters). The "
        "standard-inverse (SI) time is that of a standard-inverse relay with R12's active "
        "pickup and TMS on the same captured current. The paper's two numbers are its "
        "proposed scheme and its conventional standard-inverse relay. N/D: the paper has no "
        "R12 operation there.", "",
    ]
    for table in dict.fromkeys(r["table"] for r in results):
        rows = [r for r in results if r["table"] == table]
        lines += [f"## Table {table}: {CASES[table]} ({rows[0]['fault']} faults), R12 in ms",
                  "", "| fault | " + " | ".join(columns) + " |",
                  "|---" * (len(columns) + 1) + "|"]
        for line in dict.fromkeys(r["line"] for r in rows):
            by_outage = {r["outage"]: r for r in rows if r["line"] == line}
            lines.append(f"| {line} | " + " | ".join(
                _cell_text(by_outage[c]) if c in by_outage else "" for c in columns) + " |")
        lines.append("")
    lines += ["## Breakers per cell", "",
              "| cell | trips (rule) | breakers open | expected | fault current ended | "
              "as expected | figure |", "|---|---|---|---|---|---|---|"]
    for r in results:
        trips = ", ".join(f"{k} ({v})" for k, v in sorted(r["trips"].items())) or "none"
        lines.append(
            f"| {r['table']} {r['line']} {r['outage']} | {trips} | "
            f"{', '.join(r['breakers_open']) or 'none'} | {', '.join(r['expected_open'])} | "
            f"{'yes' if r['cleared'] else 'no'} | "
            f"{'yes' if r['as_expected'] else 'NO: ' + r['why']} | "
            f"[currents]({slug(r)}/currents.png) |")
    lines += ["", "Each cell's report, figure, capture and logs are in `<table>-<line>-"
              "<outage>-<fault>/`. The figures are the paper's Figs. 11-14 for their cells: "
              "Fig. 11 is IV-L12-none, Fig. 12 V-L23-none (pole-pole); Figs. 13 and 14 the "
              "same cells with `--fault pole-ground`."]
    return "\n".join(lines) + "\n"

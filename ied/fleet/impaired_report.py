"""The impaired-network part of a fleet report: what the impairment stage did to the frames,
what the relays' GOOSE subscribers made of them, and, against an unimpaired run of the same
scenario, whether the decisions are the same and what the impairment cost in operate time.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from ied.fleet.decisions import Log, first_trips, outcome
from ied.fleet.run import ImpairedRun
from ied.runtime.log_events import BREAKER_OPEN

_COUNTERS = ("offered", "lost", "duplicated", "reordered", "delayed")


@dataclass(frozen=True, slots=True)
class Operation:
    """A relay's first trip (rule, ms from inception) and its breaker's opening (ms)."""

    rule: int
    trip_ms: float
    open_ms: float | None


def operations(logs: Mapping[str, Log], grid_name: str, t0: float) -> dict[str, Operation]:
    """Every tripping relay's operation, on the model time axis from `t0` (the inception)."""
    opened = {r["relay"]: (r["model_time_s"] - t0) * 1000 for r in logs[grid_name]
              if r.get("event") == BREAKER_OPEN}
    return {name: Operation(int(trip["rule"]), (trip["time"] - t0) * 1000, opened.get(name))
            for name, trip in first_trips(logs, grid_name).items()}


def same_decisions(impaired: Mapping[str, Log], unimpaired: Mapping[str, Log], grid_name: str
                   ) -> bool:
    """The same relays tripped by the same rules, and the same of their breakers opened (a
    breaker opened for a relay that logged no trip is not compared)."""
    def decided(logs: Mapping[str, Log]) -> tuple[dict[str, int], frozenset[str]]:
        trips, opened = outcome(logs, grid_name)
        return trips, opened & trips.keys()
    return decided(impaired) == decided(unimpaired)


def _totals(counters: Mapping[str, Mapping[str, Mapping[str, float]]], direction: str
            ) -> dict[str, float]:
    total: dict[str, float] = dict.fromkeys((*_COUNTERS, "delay_ms_total", "delay_ms_max"), 0)
    for by_direction in counters.values():
        c = by_direction[direction]
        for key in total:
            total[key] = max(total[key], c[key]) if key == "delay_ms_max" else total[key] + c[key]
    return total


def _counter_row(label: str, c: Mapping[str, float]) -> str:
    mean = c["delay_ms_total"] / c["delayed"] if c["delayed"] else 0.0
    return (f"| {label} | " + " | ".join(str(int(c[k])) for k in _COUNTERS)
            + f" | {mean:.2f} | {c['delay_ms_max']:.2f} |")


def stage_lines(impairment: ImpairedRun, goose_events: Mapping[str, int],
                unimpaired: Mapping[str, int] | None = None) -> list[str]:
    """What the stage did, and what the subscribers counted (beside the same counts of an
    unimpaired run: a fleet has stale streams and duplicates of its own)."""
    spec = impairment.plan.spec
    kinds = "GOOSE and Sampled Values" if spec.sv else (
        "GOOSE only (Sampled Values pass in the kernel, untouched)")
    lines = ["## Impaired network", "",
             f"- Impairment `{spec.text()}`, seed {impairment.plan.seed}, on the ports of "
             f"{', '.join(impairment.ports)}; per port and direction its own seeded draw",
             f"- Impaired: {kinds}; direction: {spec.direction}",
             f"- The impairment stage (`ied impair`, one process) used "
             f"{impairment.cpu_s:.2f} s CPU over the whole run", "",
             "What the stage did (to-host: from the bridge to the IED; from-host: the IED's "
             "own frames; a duplicate counts once in `duplicated`, its copies in `delayed`):", "",
             "| port, direction | offered | lost | duplicated | reordered | delayed "
             "| mean delay ms | max delay ms |", "|---|---|---|---|---|---|---|---|"]
    for direction in ("to-host", "from-host"):
        lines.append(_counter_row(f"all, {direction}", _totals(impairment.counters, direction)))
    for port, by_direction in sorted(impairment.counters.items()):
        for direction, c in by_direction.items():
            lines.append(_counter_row(f"{port}, {direction}", c))
    lines += ["", "What the relays' GOOSE subscribers counted during the scenario (from the "
              "grid's start to its end), all relays together:", ""]
    if unimpaired is None:
        lines += ["| kind: reason | frames |", "|---|---|"]
        lines += [f"| {key} | {n} |" for key, n in sorted(goose_events.items())]
    else:
        lines += ["| kind: reason | unimpaired | impaired |", "|---|---|---|"]
        lines += [f"| {key} | {unimpaired.get(key, 0)} | {goose_events.get(key, 0)} |"
                  for key in sorted(set(goose_events) | set(unimpaired))]
    return [*lines, ""]


def comparison_lines(impaired: Mapping[str, Operation], unimpaired: Mapping[str, Operation],
                     same: bool) -> list[str]:
    """Decisions against the unimpaired run (`same`: same_decisions), and each operation's
    cost in ms."""
    def ms(value: float | None) -> str:
        return "-" if value is None else f"{value:.2f}"

    def cost(a: float | None, b: float | None) -> str:
        return "-" if a is None or b is None else f"{a - b:+.2f}"

    lines = ["## Against the unimpaired run", "",
             f"**{'Same decisions' if same else 'DIFFERENT decisions'}** (relays, trip "
             "rules, breakers) as the same scenario without impairment.", "",
             "| relay | rule (unimpaired / impaired) | trip ms | impaired | cost ms "
             "| breaker open ms | impaired | cost ms |", "|---|---|---|---|---|---|---|---|"]
    for relay in sorted(set(impaired) | set(unimpaired)):
        a, b = impaired.get(relay), unimpaired.get(relay)
        lines.append(
            f"| {relay} | {b.rule if b else '-'} / {a.rule if a else '-'} | "
            f"{ms(b.trip_ms if b else None)} | {ms(a.trip_ms if a else None)} | "
            f"{cost(a.trip_ms if a else None, b.trip_ms if b else None)} | "
            f"{ms(b.open_ms if b else None)} | {ms(a.open_ms if a else None)} | "
            f"{cost(a.open_ms if a else None, b.open_ms if b else None)} |")
    return [*lines, ""]

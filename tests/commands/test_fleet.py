"""The closed loop in namespaces: `ied fleet` with the grid-state publisher and the R12
neighbourhood of relay daemons (R12, R21, R23, R24, R25, R32, R42, R52) at 4800 SV samples/s,
through the paper's fault cases. What is asserted comes from the processes' own logs and
from the capture of the bridge."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
import yaml

from ied.fleet.run import read_log

pytestmark = [pytest.mark.netns]

REPO = Path(__file__).resolve().parents[2]
NEIGHBOURHOOD = "R12,R21,R23,R24,R25,R32,R42,R52"
# As in test_relay.py: the paper's 5 ms between a downstream breaker opening (24 ms) and the
# delayed trip (29 ms) must also hold the trip GOOSE's way through a loaded 2-core host.
RELAY_RESET_MS = 30


@pytest.fixture(scope="module")
def config(tmp_path_factory: pytest.TempPathFactory) -> Path:
    data = yaml.safe_load((REPO / "configs" / "microgrid.yaml").read_text())
    data["protection"]["coordination_ms"]["t_relay_reset"] = RELAY_RESET_MS
    path = tmp_path_factory.mktemp("config") / "microgrid.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def fleet(lab_tools: None, tmp_path: Path, config: Path, scenario: dict[str, Any]
          ) -> tuple[dict[str, list[dict[str, Any]]], str]:
    tmp_path.mkdir(parents=True, exist_ok=True)
    path = tmp_path / "scenario.yaml"
    path.write_text(yaml.safe_dump(scenario))
    out = tmp_path / "out"
    done = subprocess.run(
        [sys.executable, "-m", "ied", "fleet", "--relays", NEIGHBOURHOOD, "--rate", "4800",
         "--scenario", str(path), "--config", str(config), "--out", str(out)],
        cwd=REPO, capture_output=True, text=True, timeout=300, check=False)
    assert done.returncode == 0, done.stderr
    logs = {p.stem: read_log(p) for p in (out / "logs").glob("*.jsonl")}
    return logs, (out / "report.md").read_text()


def trips(logs: dict[str, list[dict[str, Any]]]) -> dict[str, int]:
    return {name: next(r["rule"] for r in records if r.get("decision") == "Trip")
            for name, records in logs.items()
            if any(r.get("decision") == "Trip" for r in records)}


def opened(logs: dict[str, list[dict[str, Any]]]) -> set[str]:
    return {r["relay"] for r in logs["GRID"] if r.get("event") == "breaker open"}


def scenario(line: str, kind: str = "pole_pole", **extra: Any) -> dict[str, Any]:
    return {"name": f"{kind} fault on {line}", "duration_ms": 200,
            "fault": {"type": kind, "line": line, "position_pct": 50, "resistance_ohm": 0.01,
                      "inception_ms": 60}, **extra}


def last_current(report: str, relay: str) -> float:
    line = next(x for x in report.splitlines() if x.startswith(f"- {relay}: peak"))
    return float(line.rsplit("last sample", 1)[1].split()[0])


def test_l12_fault_trips_r12_and_r21_and_the_current_ends(
        lab_tools: None, tmp_path: Path, config: Path) -> None:
    logs, report = fleet(lab_tools, tmp_path, config, scenario("L12"))
    tripped = trips(logs)
    assert tripped.get("R12") == 1 and tripped.get("R21") == 1, tripped
    assert {"R12", "R21"} <= opened(logs)
    assert abs(last_current(report, "R12")) < 1.0 and abs(last_current(report, "R21")) < 1.0
    assert "no expert information" in report or "tshark is not installed" in report


def test_l23_fault_with_r23_healthy_is_cleared_by_r23_and_r32(
        lab_tools: None, tmp_path: Path, config: Path) -> None:
    logs, _ = fleet(lab_tools, tmp_path, config, scenario("L23"))
    tripped = trips(logs)
    assert tripped.get("R23") == 1 and tripped.get("R32") == 1, tripped
    assert "R12" not in tripped, tripped
    assert {"R23", "R32"} <= opened(logs)


def test_l23_fault_with_r23_silent_trips_r12_as_backup(
        lab_tools: None, tmp_path: Path, config: Path) -> None:
    logs, _ = fleet(lab_tools, tmp_path, config,
                    scenario("L23", silenced_relays=["R23"]))
    assert "R23" not in logs  # silenced: never started
    tripped = trips(logs)
    assert tripped.get("R12") == 3, tripped
    assert "R12" in opened(logs)


def test_pole_ground_fault_on_l12_trips_r12(lab_tools: None, tmp_path: Path,
                                            config: Path) -> None:
    logs, _ = fleet(lab_tools, tmp_path, config, scenario("L12", kind="pole_ground"))
    tripped = trips(logs)
    assert "R12" in tripped, tripped
    assert "R12" in opened(logs)


def test_decisions_and_breakers_are_the_same_with_every_core_busy(
        lab_tools: None, tmp_path: Path, config: Path) -> None:
    """The fleet's outcome is a function of the scenario alone (docs/pacing.md): the L23
    fault with R23 healthy, once on the host as it is and once with one busy-loop process
    per core beside the fleet, gives the same trips, rules and breakers."""
    case = scenario("L23")
    idle_logs, _ = fleet(lab_tools, tmp_path / "idle", config, case)
    burners = [subprocess.Popen([sys.executable, "-c", "while True: pass"])
               for _ in range(os.cpu_count() or 1)]
    try:
        busy_logs, _ = fleet(lab_tools, tmp_path / "busy", config, case)
    finally:
        for burner in burners:
            burner.kill()
            burner.wait()
    assert trips(busy_logs) == trips(idle_logs)
    assert opened(busy_logs) == opened(idle_logs)
    assert trips(idle_logs).get("R23") == 1, trips(idle_logs)

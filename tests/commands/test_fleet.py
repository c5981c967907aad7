"""The closed loop in namespaces: `ied fleet` with the grid-state publisher and relay
daemons. The R12 neighbourhood (R12, R21, R23, R24, R25, R32, R42, R52) at 4800 SV
samples/s, idle, with every core busy and with every stream authenticated; R21 killed with
SIGKILL before and during an L12 fault, and started again by the fleet's supervisor; then
the main job's scenario on the whole fleet at the SCD's rate (every other shipped one with
`pytest -m slow`), against the scenario's own `expect`. What is asserted comes from the
processes' own logs and from the capture of the bridge."""

from __future__ import annotations

import bisect
import json
import os
import subprocess
import sys
from collections import Counter
from datetime import datetime
from pathlib import Path
from typing import Any

import pytest
import yaml

from ied.ethernet import parse_header
from ied.fleet.run import read_log
from ied.goose.pdu import decode_pdu as goose_pdu
from ied.goose.stream import GOOSE_ETHERTYPE
from ied.grid.scenario import load_scenario
from ied.grid.topology import load_grid
from ied.link.pcap import PcapReader
from ied.relay.wiring import relay_wiring
from ied.render import decode_packet
from ied.runtime.child_output import LineReader
from ied.runtime.log_events import (
    GRID_STOPPED,
    RELAY_RESTARTED,
    RELAY_RUNNING,
    RELAY_STOPPED,
    RELAYS_PACED_AGAIN,
)
from ied.scl.loader import load
from ied.scl.resolve import resolve_ied
from ied.security.extension import authenticate
from ied.security.keys import load_keystore
from ied.supervision import Kind
from ied.sv.pdu import decode_pdu as sv_pdu
from ied.sv.stream import SV_ETHERTYPE

pytestmark = [pytest.mark.netns]

REPO = Path(__file__).resolve().parents[2]
NEIGHBOURHOOD = "R12,R21,R23,R24,R25,R32,R42,R52"
SCENARIOS = sorted((REPO / "configs" / "scenarios").glob("*.yaml"))
L12 = REPO / "configs" / "scenarios" / "l12-pole-pole.yaml"
# The whole fleet live costs about 45 s a scenario: the test command runs the main job's
# (L12), `pytest -m slow` the others. tests/fleet/test_memory.py runs every one of them on
# the whole fleet in memory (the same nodes), and the neighbourhood runs above and in
# tests/fleet/test_impaired.py take L23 and L23 with R23 silent live.
WHOLE_FLEET = [pytest.param(p, id=p.stem, marks=() if p == L12 else pytest.mark.slow)
               for p in SCENARIOS]


@pytest.fixture(scope="module")
def config() -> Path:
    """The shipped configuration, the paper's 5 ms t_reset included."""
    return REPO / "configs" / "microgrid.yaml"


def fleet(lab_tools: None, tmp_path: Path, config: Path, scenario: dict[str, Any],
          *extra: str, rate: str = "4800") -> tuple[dict[str, list[dict[str, Any]]], str]:
    tmp_path.mkdir(parents=True, exist_ok=True)
    path = tmp_path / "scenario.yaml"
    path.write_text(yaml.safe_dump(scenario))
    out = tmp_path / "out"
    done = subprocess.run(
        [sys.executable, "-m", "ied", "fleet", "--relays", NEIGHBOURHOOD, "--rate", rate,
         "--scenario", str(path), "--config", str(config), "--out", str(out), *extra],
        cwd=REPO, capture_output=True, text=True, timeout=300, check=False)
    assert done.returncode == 0, done.stderr
    logs = {p.stem: read_log(p) for p in (out / "logs").glob("*.jsonl")}
    assert_paced_throughout(logs)
    return logs, (out / "report.md").read_text()


def assert_paced_throughout(logs: dict[str, list[dict[str, Any]]]) -> None:
    """No relay was dropped from the pacing: the outcome is then the scenario's alone."""
    dropped = [r for r in logs["GRID"] if r.get("event") == "relays not advancing: no "
               "longer paced"]
    assert not dropped, dropped


def trips(logs: dict[str, list[dict[str, Any]]]) -> dict[str, int]:
    return {name: next(r["rule"] for r in records if r.get("decision") == "Trip")
            for name, records in logs.items()
            if any(r.get("decision") == "Trip" for r in records)}


def opened(logs: dict[str, list[dict[str, Any]]]) -> set[str]:
    return {r["relay"] for r in logs["GRID"] if r.get("event") == "breaker open"}


def instants(logs: dict[str, list[dict[str, Any]]]) -> set[tuple[Any, ...]]:
    """Every decision of every relay and every breaker opening, at its model instant."""
    return ({(name, r["decision"], r["time"], r.get("rule")) for name, records in logs.items()
             for r in records if "decision" in r}
            | {(r["relay"], r["model_time_s"]) for r in logs["GRID"]
               if r.get("event") == "breaker open"})


def given_up(logs: dict[str, list[dict[str, Any]]]) -> int:
    return next(r["statuses_given_up"] for r in logs["GRID"] if r.get("event") == GRID_STOPPED)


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
    assert_every_value_named(tmp_path / "out" / "capture.pcap")


def assert_every_value_named(capture: Path) -> None:
    """`ied decode --scl` names every value of the fleet's own capture from the SCD, and
    no frame disagrees with its control block."""
    done = subprocess.run([sys.executable, "-m", "ied", "decode", str(capture), "--json",
                           "--scl", str(REPO / "scl" / "microgrid.scd")],
                          cwd=REPO, capture_output=True, text=True, timeout=300, check=False)
    assert done.returncode == 0, done.stderr
    records = [json.loads(line) for line in done.stdout.splitlines()]
    assert {r["protocol"] for r in records} == {"goose", "sv"}
    for r in records:
        blocks = [r] if r["protocol"] == "goose" else r["asdus"]
        for block in blocks:
            assert block["scl"] is not None and block["scl"]["mismatch"] == [], block
        values = r["allData"] if r["protocol"] == "goose" else [
            s for a in r["asdus"] for s in a["samples"]]
        assert all("ref" in v for v in values), r


def test_decisions_and_breakers_are_the_same_with_every_core_busy(
        lab_tools: None, tmp_path: Path, config: Path) -> None:
    """The fleet's outcome is a function of the scenario alone (docs/pacing.md): the L23
    fault with R23 healthy, once on the host as it is and once with one busy-loop process
    per core beside the fleet, gives the same trips, rules and breakers, and every decision
    and breaker opening at the same model instant, to the sample."""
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
    assert instants(busy_logs) == instants(idle_logs)
    # every status the relays sent reached the grid within the shipped status wait
    assert [given_up(logs) for logs in (idle_logs, busy_logs)] == [0, 0]


def test_with_every_stream_authenticated_the_l12_fault_is_decided_the_same(
        lab_tools: None, tmp_path: Path, config: Path) -> None:
    """`ied fleet --keys` with a key file for every control block of the SCD: the shipped
    L12 case gives its expected trips (R12 and R21 by rule 1) and breakers, no relay refused
    a frame for its tag, every relay required tags on all it subscribes to, and every
    GOOSE and SV frame on the bridge carries a valid tag in its security extension."""
    keys = tmp_path / "keys.yaml"
    subprocess.run([sys.executable, "-m", "ied", "keys", "generate", "--seed", "fleet-test",
                    "-o", str(keys)], cwd=REPO, check=True, capture_output=True, timeout=120)
    case = load_scenario(L12, load_grid(config))
    logs, report = fleet(lab_tools, tmp_path, config, yaml.safe_load(L12.read_text()),
                         "--keys", str(keys))
    assert trips(logs) == dict(case.expected_trips or {}) == {"R12": 1, "R21": 1}
    assert opened(logs) == case.expected_breakers
    doc = load(REPO / "scl" / "microgrid.scd")
    for name in NEIGHBOURHOOD.split(","):
        wiring = relay_wiring(resolve_ied(doc, name))
        (running,) = [r for r in logs[name] if r.get("event") == RELAY_RUNNING]
        assert set(running["authenticated"]) >= {
            wiring.status.gocb_ref, wiring.measurement.stream.sv_id,
            *(n.stream.gocb_ref for n in wiring.neighbours)}, running
        (stopped,) = [r for r in logs[name] if r.get("event") == RELAY_STOPPED]
        counters = {**stopped["counters"]["goose"], **stopped["counters"]["sv"]}
        assert not [c for c in counters if c.startswith("rejected:auth-")], counters
        assert counters["accepted:sample"] > 0
    assert "no expert information" in report or "tshark is not installed" in report
    store = load_keystore(keys)
    verdicts: Counter[tuple[int, str | None]] = Counter()
    with PcapReader(tmp_path / "out" / "capture.pcap") as capture:
        for packet in capture:
            dst, src, rest = packet.l2()
            header = parse_header(dst, src, rest)
            stream = (goose_pdu(rest, header.apdu_start, header.apdu_stop).gocb_ref
                      if header.ethertype == GOOSE_ETHERTYPE else
                      sv_pdu(rest, header.apdu_start, header.apdu_stop)[0][0].sv_id)
            verdicts[header.ethertype, authenticate(rest, header, store.ring(stream), 0.0)] += 1
    assert set(verdicts) == {(GOOSE_ETHERTYPE, None), (SV_ETHERTYPE, None)}, verdicts


@pytest.mark.parametrize("path", WHOLE_FLEET)
def test_every_shipped_scenario_does_what_it_says_on_the_whole_fleet(
        lab_tools: None, tmp_path: Path, path: Path) -> None:
    """The scenario file's `expect` (which its comment puts in words) against the whole
    fleet's logs, on the shipped configuration and settings, as `ied fleet` runs it."""
    grid = load_grid(REPO / "configs" / "microgrid.yaml")
    case = load_scenario(path, grid)
    assert case.expected_trips is not None and case.expected_breakers is not None, \
        f"{path.name} states no expectation"
    out = tmp_path / "out"
    done = subprocess.run([sys.executable, "-m", "ied", "fleet", "--scenario", str(path),
                           "--out", str(out)],
                          cwd=REPO, capture_output=True, text=True, timeout=600, check=False)
    assert done.returncode == 0, done.stderr
    logs = {p.stem: read_log(p) for p in (out / "logs").glob("*.jsonl")}
    assert_paced_throughout(logs)
    assert trips(logs) == dict(case.expected_trips)
    assert opened(logs) == case.expected_breakers
    report = (out / "report.md").read_text()
    assert "**As expected.**" in report
    assert "![currents](currents.png)" in report  # the figure, drawn from this run
    assert (out / "currents.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


R21_STATUS = "R21PROT/LLN0$GO$gcbStatus"


def wall(record: dict[str, Any]) -> float:
    return datetime.fromisoformat(record["timestamp"]).timestamp()


class Wire:
    """The capture on the model's time axis: R21's status frames, and the model time of a
    wall-clock instant (that of the last SV sample captured by then; before the grid's
    first sample, the wall clock, which the relays' clocks then follow)."""

    def __init__(self, capture: Path) -> None:
        self.r21: list[tuple[float, dict[str, Any]]] = []   # (wall, record)
        self._walls: list[float] = []
        self._models: list[float] = []
        counted: tuple[int, int] | None = None
        sv_id: str | None = None
        with PcapReader(capture) as reader:
            for packet in reader:
                record = decode_packet(packet.index, *packet.l2())
                if record is None or "error" in record:
                    continue
                if record["protocol"] == "goose" and record["gocbRef"] == R21_STATUS:
                    self.r21.append((packet.timestamp, record))
                elif record["protocol"] == "sv":
                    asdu = record["asdus"][-1]
                    sv_id = sv_id or asdu["svID"]   # one merging unit's clock is the model's
                    if asdu["svID"] != sv_id:
                        continue
                    rate = asdu["smpRate"]
                    total, last = counted or (asdu["smpCnt"], asdu["smpCnt"])
                    total += (asdu["smpCnt"] - last) % rate
                    counted = (total, asdu["smpCnt"])
                    self._walls.append(packet.timestamp)
                    self._models.append(total / rate)

    def model(self, at: float) -> float:
        i = bisect.bisect_right(self._walls, at)
        if i == 0:
            return self._models[0] - (self._walls[0] - at)
        return self._models[i - 1]


def subscribers_of(relay: str) -> list[str]:
    doc = load(REPO / "scl" / "microgrid.scd")
    return [name for name in NEIGHBOURHOOD.split(",")
            if relay in relay_wiring(resolve_ied(doc, name)).roles.names]


def assert_killed_seen_stale_then_restarted(logs: dict[str, list[dict[str, Any]]],
                                            capture: Path) -> float:
    """R21 died once and came back in its configured state with a new stNum sequence; each
    relay subscribed to it found it stale within the TAL of its last frame, then logged
    its restart; the grid stopped waiting for R21 at its death and waited for it again
    once it ran. Returns the wall time R21 said it was running again."""
    lives = [r for r in logs["R21"] if r.get("event") == RELAY_RUNNING]
    (note,) = [r for r in logs["R21"] if r.get("event") == RELAY_RESTARTED]
    assert len(lives) == 2 and note["killed"] and note["ended"] == "SIGKILL", lives
    assert lives[1]["group"] == lives[0]["group"]     # the configured group again
    (stopped,) = [r for r in logs["GRID"] if r.get("event") == "relays stopped: no longer paced"]
    (again,) = [r for r in logs["GRID"] if r.get("event") == RELAYS_PACED_AGAIN]
    assert stopped["relays"] == again["relays"] == ["R21"], (stopped, again)
    assert wall(again) > wall(lives[1]), again
    wire = Wire(capture)
    counters = [(r["stNum"], r["sqNum"]) for _, r in wire.r21]
    (anew,) = [i for i in range(1, len(counters)) if counters[i] < counters[i - 1]]
    assert counters[anew] == (1, 0), counters[anew - 1:anew + 1]   # the new sequence
    last_wall, last = wire.r21[anew - 1]
    tal = last["timeAllowedtoLive"] / 1000
    peers = subscribers_of("R21")
    assert {"R12", "R32", "R42", "R52"} <= set(peers), peers
    for peer in peers:
        # from R21's last frame before the kill on, to its restart: a busy host may make a
        # heartbeat or the cold new process's first retransmission look late (stale, then
        # recovered in milliseconds) before the kill or after the restart, which is not this
        seen = [r for r in logs[peer] if r.get("stream") == R21_STATUS
                and r.get("kind") in (Kind.STALE, Kind.RESTART) and wall(r) >= last_wall]
        assert [r["kind"] for r in seen[:2]] == [Kind.STALE, Kind.RESTART], (peer, seen)
        late = wire.model(wall(seen[0])) - wire.model(last_wall)
        assert tal / 2 < late <= tal + 0.02, (peer, late, tal)
    return wall(lives[1])


def assert_nobody_tripped_after(logs: dict[str, list[dict[str, Any]]], back: float) -> None:
    """No trip anywhere once R21 is running again, and none by R21 in its second life."""
    late = [(name, r) for name, records in logs.items() for r in records
            if r.get("decision") in ("Trip", "TripDelayed") and wall(r) >= back]
    assert late == [], late


def test_a_relay_killed_before_a_fault_is_backed_up_and_comes_back_without_a_trip(
        lab_tools: None, tmp_path: Path, config: Path) -> None:
    """R21 killed in steady state and started again only after the fault: its peers find it
    stale at its heartbeat's TAL (2 s), so at the L12 fault R12 trips by rule 3 (its
    opposite adjacent failed, Fig. 7), and bus 2's other infeeds back R21 up by rule 3,
    which ends the fault. R21 then comes back; nobody trips. Its restart is due at about
    2.45 s of model time, after the last backup breaker opened (about 2.31 s), when the
    current left at R21's end is below its pickup: a process's
    start takes wall time while the grid runs on, so a restart due during the fault would
    come up before or after the clearing as fast as the host is (README, Crashes and
    restarts)."""
    case = scenario("L12", duration_ms=4000)
    case["fault"]["inception_ms"] = 2150
    logs, report = fleet(lab_tools, tmp_path, config, case, "--kill", "R21@50ms",
                         "--restart-after", "2400", rate="1000")
    tripped = trips(logs)
    assert tripped.get("R12") == 3, tripped
    assert "R21" not in tripped and set(tripped.values()) == {3}, tripped
    assert "R12" in opened(logs) and "R21" not in opened(logs)
    assert abs(last_current(report, "R12")) < 1.0 and abs(last_current(report, "R21")) < 1.0
    back = assert_killed_seen_stale_then_restarted(logs, tmp_path / "out" / "capture.pcap")
    assert_nobody_tripped_after(logs, back)
    assert "## Relays that died (fleet supervisor)" in report
    assert "| R21 | SIGKILL (--kill) | " in report and "Restarts: R21 1x" in report
    assert f"- Breakers open at the end: {', '.join(sorted(opened(logs)))}" in report


def test_a_relay_killed_during_a_fault_is_backed_up_and_comes_back_without_a_trip(
        lab_tools: None, tmp_path: Path, config: Path) -> None:
    """R21 killed 5 ms into the L12 fault, after its pickup GOOSE and before its trip: R12
    still trips by rule 1 (R21's pickup is valid until its TAL), R21's breaker stays closed,
    and bus 2's other infeeds clear the fault by rule 3. R21's restart is due 500 ms of
    model time after its death was noticed, well after the clearing (about 134 ms after
    inception), as above."""
    logs, report = fleet(lab_tools, tmp_path, config, scenario("L12", duration_ms=2000),
                         "--kill", "R21@fault+5ms", "--restart-after", "500", rate="1000")
    tripped = trips(logs)
    assert tripped.get("R12") == 1, tripped
    assert "R21" not in tripped and {r for r, rule in tripped.items() if rule != 3} == {"R12"}
    assert "R12" in opened(logs) and "R21" not in opened(logs) and len(opened(logs)) > 1
    assert abs(last_current(report, "R12")) < 1.0 and abs(last_current(report, "R21")) < 1.0
    back = assert_killed_seen_stale_then_restarted(logs, tmp_path / "out" / "capture.pcap")
    assert_nobody_tripped_after(logs, back)
    assert "Restarts: R21 1x" in report


def test_a_fleet_stopped_by_sigterm_removes_its_processes_and_namespaces(
        lab_tools: None, tmp_path: Path) -> None:
    """`timeout` or `kill` stops `ied fleet` as Ctrl-C does: its relays, grid and capture
    end and its lab's namespaces go, and it exits 143."""
    fleet_run = subprocess.Popen(
        [sys.executable, "-m", "ied", "fleet", "--relays", "R12,R21", "--scenario", str(L12),
         "--out", str(tmp_path / "out")],
        cwd=REPO, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        assert fleet_run.stderr is not None
        LineReader(fleet_run.stderr, "ied fleet").expect(
            lambda line: "every relay hears its neighbours" in line, 120)
        lab = f"fleet-{fleet_run.pid}-"
        started = [n for n in netns_names() if n.startswith(lab)]
        assert len(started) == 4, started  # the bridge's, R12's, R21's and the grid's
        children = child_pids(fleet_run.pid)
        assert len(children) >= 3, children  # two relays and the capture at least
        fleet_run.terminate()
        assert fleet_run.wait(timeout=60) == 143
    finally:
        if fleet_run.poll() is None:
            fleet_run.kill()
    assert [n for n in netns_names() if n.startswith(lab)] == []
    # every process of the run (relays, capture, and the grid that starts just as the
    # signal comes) names the run's folder on its command line
    assert processes_naming(str(tmp_path)) == []


def netns_names() -> list[str]:
    listed = subprocess.run(["ip", "netns", "list"], capture_output=True, text=True, check=True)
    return [line.split(" ", 1)[0] for line in listed.stdout.splitlines()]


def processes_naming(text: str) -> list[str]:
    """The command lines that contain `text` (from /proc)."""
    found = []
    for cmdline in Path("/proc").glob("[0-9]*/cmdline"):
        try:
            argv = cmdline.read_bytes().replace(b"\0", b" ").decode(errors="replace")
        except OSError:
            continue  # ended while we looked
        if text in argv:
            found.append(argv)
    return found


def child_pids(parent: int) -> list[int]:
    """The processes whose parent is `parent` (from /proc: no psutil needed)."""
    pids = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue  # ended while we looked
        if int(fields[1]) == parent:
            pids.append(int(stat.parent.name))
    return pids

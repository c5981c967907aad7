"""`ied grid`'s paced schedule (PacedSamples) on a node and a daemon stand-in, with real
progress marks and a real simulator board: behind real time it makes the samples that are
due, up to the lead, sends them in one go and ticks the board once; it never makes sample n
before every paced relay has processed n - lead, nor before it has heard the last status
each paced relay sent."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pytest

from ied.commands.grid import GONE_EVERY, STATUS_WAIT_MS, PacedSamples
from ied.runtime.log_events import RELAYS_PACED_AGAIN
from ied.runtime.pacing import ProgressMark, RelayMarks, SimulatorBoard, board_path, model_time
from ied.simulator.node import GridOutput

RATE = 4800
STATUS_WAIT = STATUS_WAIT_MS / 1000  # seconds, as the grid runs it with the shipped default


@dataclass
class Condition:
    def next_deadline(self) -> float:
        return float("inf")


@dataclass
class Node:
    """Sample n (from 1, as the grid numbers them) is due at n / RATE and carries smpCnt n."""

    condition: Condition = field(default_factory=Condition)
    samples_sent: int = 0
    time_s: float = 0.0
    status_heard: dict[str, int] = field(default_factory=lambda: {"R12": 0})  # relay -> stNum
    prepared: list[int] = field(default_factory=list)  # the samples made ahead, in order

    def next_sample(self) -> float:
        return self.samples_sent / RATE

    def rebase(self, now: float) -> float:
        return 0.0

    def prepare(self, utc: float) -> None:
        if self.samples_sent + 1 not in self.prepared:
            self.prepared.append(self.samples_sent + 1)

    def sample(self, now: float, utc: float) -> GridOutput:
        self.samples_sent += 1
        self.time_s = self.samples_sent / RATE
        return GridOutput(frames=[b"sample %d" % self.samples_sent])

    def poll(self, now: float, utc: float) -> GridOutput:
        return GridOutput()


class Loop:
    stopped = False

    def clock(self) -> float:
        return 0.0

    def stop(self) -> None:
        self.stopped = True


@dataclass
class Log:
    infos: list[tuple[str, dict[str, Any]]] = field(default_factory=list)

    def warning(self, *_: Any, **__: Any) -> None: ...

    def info(self, event: str, **fields: Any) -> None:
        self.infos.append((event, fields))


@dataclass
class Daemon:
    sends: list[list[bytes]] = field(default_factory=list)
    loop: Loop = field(default_factory=Loop)
    log: Log = field(default_factory=Log)

    def emit(self, out: GridOutput) -> None:
        if out.frames:
            self.sends.append(list(out.frames))

    def receive_waiting(self, node: Node, now: float) -> bool:
        return False

    def utc(self) -> float:
        return 1.7e9


@pytest.fixture
def paced(tmp_path: Path) -> tuple[PacedSamples, Daemon, ProgressMark, SimulatorBoard]:
    mark = ProgressMark(tmp_path / "R12.pace")
    marks = RelayMarks(tmp_path, ["R12"], rate=RATE, lead=4, first_sample=1)
    board = SimulatorBoard(board_path(tmp_path), 1 / RATE)
    daemon = Daemon()
    schedule = PacedSamples(daemon, Node(), marks, board, duration=1.0, status_wait=STATUS_WAIT)
    return schedule, daemon, mark, board


def test_behind_real_time_the_samples_due_go_in_one_send_up_to_the_lead(
        paced: tuple[PacedSamples, Daemon, ProgressMark, SimulatorBoard],
        tmp_path: Path) -> None:
    schedule, daemon, mark, _ = paced
    now = 0.1  # 480 samples due
    schedule.fire(now)  # the relay has processed nothing: samples 1..4 need none
    assert daemon.sends == [[b"sample %d" % n for n in (1, 2, 3, 4)]]
    assert model_time(board_path(tmp_path)) == pytest.approx(4 / RATE)  # ticked after them
    schedule.fire(now)  # sample 5 needs sample 1 processed
    assert len(daemon.sends) == 1 and schedule.holds == 1
    mark.write(2)  # processed up to smpCnt 2: samples 5 and 6 may go
    schedule._retry_at = 0.0  # the hold's poll interval is over
    schedule.fire(now)
    assert daemon.sends[1] == [b"sample 5", b"sample 6"]


def lockstep(tmp_path: Path) -> tuple[PacedSamples, Daemon, Node, ProgressMark]:
    """Lead 1, one paced relay (R12) whose status the grid hears."""
    mark = ProgressMark(tmp_path / "R12.pace")
    marks = RelayMarks(tmp_path, ["R12"], rate=RATE, lead=1, first_sample=1)
    daemon, node = Daemon(), Node()
    board = SimulatorBoard(board_path(tmp_path), 1 / RATE)
    schedule = PacedSamples(daemon, node, marks, board, duration=1.0, status_wait=STATUS_WAIT)
    return schedule, daemon, node, mark


def test_with_lead_1_it_is_lockstep_one_sample_per_send(tmp_path: Path) -> None:
    schedule, daemon, _, mark = lockstep(tmp_path)
    for n in range(1, 4):
        schedule._retry_at = 0.0
        schedule.fire(0.1)
        mark.write(n)
    assert daemon.sends == [[b"sample 1"], [b"sample 2"], [b"sample 3"]]


def test_while_it_holds_the_fleet_it_makes_the_next_sample_ahead(tmp_path: Path) -> None:
    """The model step is off the fleet's critical path: made while the relays work."""
    schedule, daemon, node, mark = lockstep(tmp_path)
    schedule.fire(0.1)
    assert node.prepared == []  # nothing held yet
    schedule._retry_at = 0.0
    schedule.fire(0.1)          # held for sample 1
    assert node.prepared == [2] and daemon.sends == [[b"sample 1"]]
    mark.write(1)
    schedule._retry_at = 0.0
    schedule.fire(0.1)
    assert daemon.sends == [[b"sample 1"], [b"sample 2"]]


def test_the_run_stops_at_its_duration_and_still_sends_what_it_made(tmp_path: Path) -> None:
    marks = RelayMarks(tmp_path, [], rate=RATE, lead=4, first_sample=1)
    daemon = Daemon()
    board = SimulatorBoard(board_path(tmp_path), 1 / RATE)
    schedule = PacedSamples(daemon, Node(), marks, board, duration=2 / RATE,
                            status_wait=STATUS_WAIT)
    schedule.fire(0.1)
    assert daemon.sends == [[b"sample 1", b"sample 2"]] and daemon.loop.stopped


def test_a_status_sent_but_not_yet_heard_holds_the_next_sample(tmp_path: Path) -> None:
    """The relay's trip left its socket before its mark, but the kernel has not delivered it
    to the grid yet: the next sample waits for it, so the trip counts at its own instant."""
    schedule, daemon, node, mark = lockstep(tmp_path)
    schedule.fire(0.1)
    mark.write(1, status_sent=7)   # processed sample 1 and sent status stNum 7
    schedule._retry_at = 0.0
    schedule.fire(0.1)
    assert daemon.sends == [[b"sample 1"]] and schedule.holds == 1
    node.status_heard["R12"] = 7   # now it has arrived
    schedule._retry_at = 0.0
    schedule.fire(0.1)
    assert daemon.sends == [[b"sample 1"], [b"sample 2"]]


def test_a_status_that_does_not_come_is_given_up_after_the_status_wait(
        tmp_path: Path) -> None:
    """Lost on an impaired port or refused by the grid: the fleet goes on, and says so."""
    schedule, daemon, _, mark = lockstep(tmp_path)
    schedule.fire(0.1)
    mark.write(1, status_sent=7)
    for now in (0.1, 0.1 + STATUS_WAIT / 2):
        schedule._retry_at = 0.0
        schedule.fire(now)
    assert daemon.sends == [[b"sample 1"]]
    schedule._retry_at = 0.0
    schedule.fire(0.1 + STATUS_WAIT)
    assert daemon.sends == [[b"sample 1"], [b"sample 2"]] and schedule.statuses_given_up == 1
    mark.write(2, status_sent=7)      # no new status: nothing to wait for
    schedule._retry_at = 0.0
    schedule.fire(0.1 + STATUS_WAIT)
    assert daemon.sends[-1] == [b"sample 3"]


def test_a_relay_that_stopped_is_waited_for_again_once_its_next_life_runs(
        tmp_path: Path) -> None:
    """Dropped at its death, it holds no sample while it is down or starting; once its new
    mark moves and stands at the sample waited for, it is paced again, its last life's
    given-up status forgotten."""
    schedule, daemon, _, mark = lockstep(tmp_path)
    for n in (1, 2):
        schedule._retry_at = 0.0
        schedule.fire(0.1)
        mark.write(n)
    mark.close()                                  # R12 stops: its mark goes
    for _ in range(3):                            # sample 3; held for R12; found gone
        schedule._retry_at = 0.0
        schedule.fire(0.1)
    assert daemon.log.infos[0] == ("relays stopped: no longer paced",
                                   {"relays": ["R12"], "model_time_s": round(3 / RATE, 6)})
    assert len(daemon.sends) == 4                 # sample 4 did not wait for it
    schedule._excused["R12"] = 7                  # a status of its last life, given up
    again = ProgressMark(tmp_path / "R12.pace")   # started again: a new mark, no sample yet
    now = 0.1 + GONE_EVERY
    schedule.fire(now)                            # first look at the new mark; sample 5
    again.write(5)
    now += GONE_EVERY
    schedule.fire(now)                            # it moved and stands at sample 5: paced
    assert daemon.log.infos[-1] == (RELAYS_PACED_AGAIN,
                                    {"relays": ["R12"], "model_time_s": round(5 / RATE, 6)})
    assert "R12" not in schedule._excused and len(daemon.sends) == 6
    schedule._retry_at = 0.0
    schedule.fire(now)                            # sample 7 waits for sample 6 again
    assert len(daemon.sends) == 6 and schedule.holds == 2
    again.write(6)
    schedule._retry_at = 0.0
    schedule.fire(now)
    assert daemon.sends[-1] == [b"sample 7"]
    again.close()

"""Hostile frames at a live `ied relay`: R12 in its own namespace, fed by the grid stand-in,
while other hosts of the lab send frames of R21's status control block. Each case shows
its outcome in the relay's counters (`ied status`, the status socket)."""

from __future__ import annotations

import time
from collections.abc import Iterator
from dataclasses import dataclass

import pytest

from ied.fleet.lab import Host, Lab
from ied.goose.publisher import GoosePublisher
from ied.goose.stream import GooseStreamConfig
from ied.link.raw import RawLink
from ied.scl.loader import load
from ied.supervision import Kind, Reason
from tests.commands.test_relay import Daemon, lone_r12, wait_healthy
from tests.relay.peers import SCD, status, wiring_of

pytestmark = [pytest.mark.netns]

TAL = 5.0  # seconds: R21's frames here stay fresh for the whole module


@dataclass
class Site:
    """R12's daemon, and R21's control block as a host of the lab publishes it."""

    r12: Daemon
    r21: GooseStreamConfig
    r21_host: Host
    r21_link: RawLink
    rogue_host: Host
    rogue_link: RawLink

    def publisher(self, host: Host, *, simulation: bool = False) -> GoosePublisher:
        return GoosePublisher(self.r21, host.mac, simulation=simulation, min_tal=TAL)

    def counts(self) -> dict[str, int]:
        counts: dict[str, int] = wait_healthy(self.r12, lambda s: True, "a status")[
            "counters"]["goose"]
        return counts

    def send(self, link: RawLink, frame: bytes, kind: str, *reasons: str) -> dict[str, int]:
        """Send one frame; R12's GOOSE counters once kind:reason has counted it, for one of
        the reasons."""
        keys = [f"{kind}:{reason}" for reason in reasons]

        def counted(counts: dict[str, int]) -> int:
            return sum(counts.get(key, 0) for key in keys)

        before = counted(self.counts())
        link.send(frame)
        reply = wait_healthy(self.r12, lambda s: counted(s["counters"]["goose"]) > before,
                             f"{' or '.join(keys)} counted")
        counts: dict[str, int] = reply["counters"]["goose"]
        return counts

    def start(self, publisher: GoosePublisher, link: RawLink) -> None:
        """The publisher's first state, accepted as a stream's first or after a restart."""
        frame = publisher.change(status(False), time.monotonic(), time.time())
        self.send(link, frame, Kind.ACCEPTED, Reason.FIRST, Reason.NEW_STATE)


@pytest.fixture(scope="module")
def site(lab_tools: None, tmp_path_factory: pytest.TempPathFactory) -> Iterator[Site]:
    run_dir = tmp_path_factory.mktemp("hostile")
    r21 = wiring_of(load(SCD), "R21").status
    with Lab() as lab, lone_r12(lab, run_dir) as (r12, _, _):
        r21_host, rogue_host = lab.add_host("r21"), lab.add_host("rogue")
        yield Site(r12, r21, r21_host, r21_host.socket(), rogue_host, rogue_host.socket())


def test_a_replayed_capture_is_rejected(site: Site) -> None:
    """R21's states 1..3 are captured; R21 restarts (stNum 1 again, newer t). Sent again,
    the capture's state 1 is a duplicate-or-replay and its state 3, whose stNum is ahead of
    the restarted sequence, is rejected by its older t instead of taken as a missed change."""
    before = site.publisher(site.r21_host)
    capture = [before.change(status(False), time.monotonic(), time.time()) for _ in range(3)]
    site.send(site.r21_link, capture[0], Kind.ACCEPTED, Reason.FIRST, Reason.NEW_STATE)
    for frame in capture[1:]:
        site.send(site.r21_link, frame, Kind.ACCEPTED, Reason.NEW_STATE)
    site.send(site.r21_link, capture[-1], Kind.REJECTED, Reason.DUPLICATE)
    site.send(site.r21_link, capture[0], Kind.REJECTED, Reason.REPLAY)
    restarted = site.publisher(site.r21_host)
    site.send(site.r21_link, restarted.change(status(False), time.monotonic(), time.time()),
              Kind.RESTART, Reason.STNUM_RESET)
    counts = site.send(site.r21_link, capture[-1], Kind.REJECTED, Reason.STNUM_AHEAD_OLDER_T)
    assert f"{Kind.MISSED_CHANGE}:{Reason.STNUM_GAP}" not in counts, counts


def test_a_frame_from_an_unexpected_source_mac_is_accepted(site: Site) -> None:
    """Plain GOOSE cannot tell who sent a frame: the source MAC is the sender's to choose
    and the SCL names none. A rogue host's frame of R21's control block, valid in every
    field it is checked by, is accepted and acted on (IEC 62351-6 is the defence)."""
    r21 = site.publisher(site.r21_host)
    site.start(r21, site.r21_link)
    forged = r21.change(status(True), time.monotonic(), time.time())
    forged = forged[:6] + site.rogue_host.mac + forged[12:]
    assert site.rogue_host.mac != site.r21_host.mac
    site.send(site.rogue_link, forged, Kind.ACCEPTED, Reason.NEW_STATE)
    wait_healthy(site.r12, lambda s: "R21" in s["neighbours_picked_up"],
                 "R21 picked up, as the rogue frame says")


def test_simulation_frames_are_rejected_out_of_simulation_mode(site: Site) -> None:
    test_set = site.publisher(site.rogue_host, simulation=True)
    frame = test_set.change(status(True), time.monotonic(), time.time())
    counts = site.send(site.rogue_link, frame, Kind.REJECTED, Reason.SIMULATION)
    assert counts[f"{Kind.REJECTED}:{Reason.SIMULATION}"] >= 1

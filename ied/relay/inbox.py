"""Neighbours' statuses wait for the sample they belong to, as in an IED's protection cycle.

A relay does not act on a neighbour's pickup when the frame arrives, but at a sample: the
sample `lead` after the one the neighbour made that status on, `lead` being how many
samples the simulator may run ahead of the slowest relay (ied.runtime.pacing). The
simulator never sends that sample before it has heard the status, so the status is in the
relay's ring before the sample, and the relay takes it at the same sample whatever the
host's load: the neighbour window and every trip it decides are then a function of the
samples alone. A status made on sample s is thus taken `lead` samples later (1 ms at the
shipped `emulation.max_lead_ms`), a fixed transfer time in the grid's time.

Where the sample is not known (no simulator paces the fleet, a peer that keeps no mark such
as a third-party IED, a neighbour gone stale) the status is taken at the next sample. One
that is not due within the next 2 x lead + 1 samples, the most pacing lets a neighbour's
sample run ahead of this relay's, is also taken at the next sample, and counted as `late`:
heard after the sample it was due at (which pacing rules out, short of a host that delivers
a frame later than the simulator heard it), or made long before (a retransmission heard by
a relay just restarted, whose origin would otherwise wrap to a second later).

Statuses due at the same sample are taken in the order of the neighbours' names, each
neighbour's in the order heard: frames of one sample from different neighbours reach the
ring in whatever order the scheduler ran them, and the machine must not see that order.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol


class StatusOrigins(Protocol):
    def locate(self, relay: str, st_num: int) -> tuple[int, int] | None:
        """(smpCnt `relay` made status `st_num` on, the simulator's lead in samples), or
        None when not known."""
        ...


@dataclass(slots=True)
class NeighbourInbox:
    """Statuses heard and not yet taken, each with the sample count it is due at, in the
    order heard; `late` counts those heard after their sample."""

    pending: list[tuple[int, str, bool]] = field(default_factory=list)
    late: int = 0

    def put(self, name: str, picked: bool, *, count: int | None, last_smp_cnt: int | None,
            rate: int | None, origin: tuple[int, int] | None) -> None:
        """A neighbour's pickup (False also for one gone stale), heard when the relay's
        sample clock stood at `count` (smpCnt `last_smp_cnt`, `rate` samples a second; None
        before the first sample), made on `origin` (ied.relay.inbox.StatusOrigins)."""
        if count is None or last_smp_cnt is None or rate is None:
            due = -1  # before the first sample: at the first
        else:
            due = count + 1
            if origin is not None:
                smp_cnt, lead = origin
                ahead = (smp_cnt + lead - last_smp_cnt) % rate
                if 0 < ahead <= 2 * lead + 1:
                    due = count + ahead
                else:
                    self.late += 1
        # never before a status heard earlier from the same neighbour
        due = max([due, *(at for at, held, _ in self.pending if held == name)])
        self.pending.append((due, name, picked))

    def take(self, count: int) -> list[tuple[str, bool]]:
        """The statuses due at the sample `count`, by neighbour name, each neighbour's in
        the order heard; they leave the inbox."""
        due = [(name, picked) for at, name, picked in self.pending if at <= count]
        if due:
            self.pending = [entry for entry in self.pending if entry[0] > count]
            due.sort(key=lambda status: status[0])  # stable: one neighbour's order stays
        return due

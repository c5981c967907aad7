"""Bounded-lag pacing of an emulated fleet, through small shared-memory files.

The relays are processes on a shared host; the protection outcome must not depend on which
of them the scheduler runs first. So the grid-state publisher (the simulator) never sends
sample n before every paced relay has processed sample n - lead, nor before it has heard the
last status each of them sent, as co-simulation engines bound the lag between federates.
With lead 1 the fleet is in lockstep: every frame a relay sent because of sample n-1 (a
pickup, a trip) is on the wire before sample n exists, so each relay sees its neighbours and
the grid sees every trip at the same sample whatever the load.

The simulator's model time is the fleet's time. Relays run their communication
(retransmissions, TAL, stream loss) on a clock that advances no faster than it
(`FleetClock`), so a peer that was merely not scheduled, or a simulator that waited for a
relay or fell behind, never makes a stream look stale. In real time that clock is the wall
clock, so TAL and stream loss keep their standard meaning.

The files live beside the relays' status sockets (a tmpfs volume under compose):
- `<relay>.pace`: two u32, the relay's last processed smpCnt + 1 (0: none yet), written after
  every frame that sample caused has been sent, and the stNum of the last status GOOSE it
  sent (0: none), written before it. The order of the two stores is x86's; a port to a
  weakly ordered CPU would put a fence between them, writer and reader. Then
  ORIGIN_SLOTS u64 (stNum in the low u32, smpCnt + 1 in the high): the sample each of its
  last statuses was made on, each slot one 8-byte store, written before the status is
  sent, so a neighbour that hears one applies it at the same sample whenever its frame
  arrived (ied.relay.inbox).
- `simulator.pace`: u64 sequence (odd while being written), f64 model time of the last
  sample, f64 monotonic time it was sent, f64 sample period (0: stopped), f64 lead in
  samples; written by the simulator at its start and after every send of samples (one, or
  a batch behind real time).
"""

from __future__ import annotations

import contextlib
import mmap
import os
import struct
import time
from collections.abc import Callable, Iterable, Mapping
from pathlib import Path
from typing import Any, NamedTuple

from ied._accel import fast

SIMULATOR_BOARD = "simulator.pace"
MAX_HOLD = 2.0      # seconds a relay may hold the fleet, or a silent simulator the clocks
ATTACH_EVERY = 0.5  # seconds between looks for a new simulator board while attached
LOOK_EVERY = 0.002  # seconds between looks for one while running on the wall clock

_MARK = struct.Struct("<II")  # smpCnt + 1 of the last sample processed; stNum of the status sent
ORIGIN_SLOTS = 16  # statuses whose sample a mark keeps: a neighbour reads one within a sample
_ORIGIN_SIZE = 8  # u64: stNum | (smpCnt + 1 of the sample it was made on) << 32
MARK_SIZE = _MARK.size + ORIGIN_SLOTS * _ORIGIN_SIZE
_SEQ = struct.Struct("<Q")
_BOARD = struct.Struct("<Qdddd")  # sequence, model time, monotonic time sent, period, lead
# The board's fields after the sequence, written on their own: pack_into clears the bytes it
# packs first, so packing the whole board would show readers a sequence of 0 mid-write.
_FIELDS = struct.Struct("<dddd")


def _origin_slot(st_num: int) -> int:
    """The u64 index of status `st_num`'s slot in a mark."""
    return (_MARK.size + (st_num % ORIGIN_SLOTS) * _ORIGIN_SIZE) // _ORIGIN_SIZE


def note_origin(mark: Any, st_num: int, smp_cnt: int) -> None:
    """Write into a mark (any writable buffer of MARK_SIZE bytes) that status `st_num` was
    made on the sample `smp_cnt`: one aligned 8-byte store through a u64 view (pack_into
    would clear the bytes first), so a reader sees both or neither."""
    with memoryview(mark) as view, view.cast("Q") as words:
        words[_origin_slot(st_num)] = (st_num & 0xFFFFFFFF) | (smp_cnt + 1) << 32


def origin_in(mark: Any, st_num: int) -> int | None:
    """The smpCnt status `st_num` was made on, from a mark; None if the mark no longer (or
    never) held it."""
    with memoryview(mark) as view, view.cast("Q") as words:
        word = words[_origin_slot(st_num)]
    smp = word >> 32
    return smp - 1 if word & 0xFFFFFFFF == st_num and smp else None


def locate_in(mark: Any, st_num: int, lead: int) -> tuple[int, int] | None:
    """(smpCnt status `st_num` was made on, `lead`), from a mark (None: no mark); None when
    it does not hold the status (ied.relay.inbox.StatusOrigins)."""
    origin = origin_in(mark, st_num) if mark is not None else None
    return None if origin is None else (origin, lead)


def board_path(run_dir: Path) -> Path:
    return run_dir / SIMULATOR_BOARD


def mark_path(status_socket: Path) -> Path:
    """A relay's progress file sits beside its status socket."""
    return status_socket.with_suffix(".pace")


def processed_index(mark: int, sent: int, rate: int, first: int = 0) -> int:
    """The index of the last sample a relay processed, from its mark (smpCnt + 1, which
    wraps every `rate` samples) and the number of samples sent so far; -1 for none. Sample
    index i carries smpCnt (i + first) mod rate. A paced relay is never a whole second
    behind, so the nearest index not after the last sent is the one."""
    if mark == 0:
        return -1
    last = sent - 1
    return last - (last + first - (mark - 1)) % rate


def _map(path: Path, size: int, *, write: bool) -> mmap.mmap:
    fd = os.open(path, os.O_RDWR | os.O_CREAT if write else os.O_RDONLY, 0o644)
    try:
        if write:
            os.ftruncate(fd, size)
        return mmap.mmap(fd, size, access=mmap.ACCESS_WRITE if write else mmap.ACCESS_READ)
    finally:
        os.close(fd)


def _map_mark(path: Path) -> tuple[mmap.mmap, int]:
    """A relay's mark, read-only, and the inode of the very file mapped (a relay started
    again writes a new one)."""
    fd = os.open(path, os.O_RDONLY)
    try:
        return mmap.mmap(fd, MARK_SIZE, access=mmap.ACCESS_READ), os.fstat(fd).st_ino
    finally:
        os.close(fd)


class ProgressMark:
    """A relay's side: the last sample it has fully processed, and the stNum of the last
    status it sent, which the simulator must have heard before its next sample."""

    def __init__(self, path: Path) -> None:
        self.path = path
        path.parent.mkdir(parents=True, exist_ok=True)
        with contextlib.suppress(FileNotFoundError):
            path.unlink()  # a new file: the simulator never reads a previous run's mark
        self._map = _map(path, MARK_SIZE, write=True)
        self._words = memoryview(self._map).cast("I")
        self._words[0] = self._words[1] = 0

    @property
    def buffer(self) -> mmap.mmap:
        """The mark, its sample first, for a C writer of at-rest samples
        (RelayNode.at_rest_taker), which send no status, and for the node, which notes in
        it the sample each status is made on (`note_origin`)."""
        return self._map

    def write(self, smp_cnt: int | None, status_sent: int = 0) -> None:
        """The status's stNum before the sample: a simulator that reads the sample finds
        the status it must wait for (x86 keeps stores in order)."""
        self._words[1] = status_sent
        if smp_cnt is not None:
            self._words[0] = smp_cnt + 1

    def close(self) -> None:
        """Gone from the directory first: the simulator stops waiting for this relay."""
        with contextlib.suppress(FileNotFoundError):
            self.path.unlink()
        self._words.release()
        self._map.close()


class SimulatorBoard:
    """The simulator's side: the model time of its last sample, and when it was sent."""

    def __init__(self, path: Path, period: float, lead: int = 1) -> None:
        self.path = path
        self.period = period
        self.lead = lead
        path.parent.mkdir(parents=True, exist_ok=True)
        with contextlib.suppress(FileNotFoundError):
            path.unlink()  # a new file: relays attached to an old one see it stopped
        self._map = _map(path, _BOARD.size, write=True)
        self._seq = 0

    def _write(self, model: float, wall: float, period: float, lead: int) -> None:
        # seqlock: readers retry while the sequence is odd or changed under them
        self._seq += 1
        _SEQ.pack_into(self._map, 0, self._seq)
        _FIELDS.pack_into(self._map, _SEQ.size, model, wall, period, lead)
        self._seq += 1
        _SEQ.pack_into(self._map, 0, self._seq)

    def tick(self, model: float, wall: float) -> None:
        """The simulator is at model time `model` at monotonic `wall`: at its start, then
        after every send of samples."""
        self._write(model, wall, self.period, self.lead)

    def close(self) -> None:
        """Stopped: the relays' clocks follow the wall clock again."""
        self._write(0.0, 0.0, 0.0, 0)
        with contextlib.suppress(FileNotFoundError):
            self.path.unlink()
        self._map.close()


class Board(NamedTuple):
    """What the simulator's board says (`SimulatorBoard` writes it)."""

    model_s: float    # model time of its last send of samples
    sent_at: float    # monotonic time of that send
    period: float     # sample period; 0 once it has stopped
    lead: float       # samples it may run ahead of the slowest paced relay

    @property
    def running(self) -> bool:
        return self.period > 0.0


class _BoardMap:
    """The simulator's board, mapped while it exists, and mapped again when a new
    simulator's board replaces it (a new file: a new inode)."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.view: mmap.mmap | None = None
        self.words: memoryview | None = None  # the board as u64 and as f64, for one read
        self.reals: memoryview | None = None
        self._inode: int | None = None

    def refresh(self) -> None:
        try:
            inode: int | None = os.stat(self.path).st_ino
        except OSError:  # none there (yet, or any more)
            inode = None
        if inode == self._inode and (inode is None) == (self.view is None):
            return
        self.close()
        self._inode = inode
        if inode is not None:
            try:
                self.view = _map(self.path, _BOARD.size, write=False)
            except (OSError, ValueError):  # gone or not yet sized: look again later
                self._inode = None
            else:
                self.words = memoryview(self.view).cast("Q")
                self.reals = memoryview(self.view).cast("d")

    def read(self) -> Board | None:
        """The board now, refreshed first; None while there is none, or a writer that died
        mid-write left it torn."""
        self.refresh()
        view = self.view
        if view is None:
            return None
        for _ in range(1000):  # seqlock, as FleetClock reads it
            seq, model, sent, period, lead = _BOARD.unpack_from(view)
            if seq & 1 == 0 and _SEQ.unpack_from(view)[0] == seq:
                return Board(model, sent, period, lead)
            os.sched_yield()  # the writer was caught mid-write: let it finish
        return None

    def close(self) -> None:
        if self.view is not None:
            assert self.words is not None and self.reals is not None
            self.words.release()
            self.reals.release()
            self.view.close()
            self.view = self.words = self.reals = None


class ModelTimeReader:
    """The simulator's model time from its board, for a watcher outside the fleet (the fleet
    runner, timing a `--kill`, asks every millisecond); None while no simulator runs. The
    board is mapped once, not opened on every call."""

    def __init__(self, board: Path) -> None:
        self._board = _BoardMap(board)

    def __call__(self) -> float | None:
        board = self._board.read()
        return board.model_s if board is not None and board.running else None

    def close(self) -> None:
        self._board.close()


def model_time(board: Path) -> float | None:
    """ModelTimeReader's answer, once."""
    reader = ModelTimeReader(board)
    try:
        return reader()
    finally:
        reader.close()


class NeighbourMarks:
    """A relay's view of its neighbours' marks and the simulator's lead: on which sample a
    status it heard was made (`locate`, for ied.relay.inbox). Each mark is mapped on first
    use and mapped again when its relay started anew (a new file); one that is not there
    (the neighbour not running, no fleet) locates nothing. The file is kept open to see
    that it was unlinked: an inode number alone may come back for the new file."""

    def __init__(self, run_dir: Path, board: Path) -> None:
        self.run_dir = run_dir
        self._board = _BoardMap(board)
        self._marks: dict[str, tuple[int, mmap.mmap]] = {}

    def _mark(self, relay: str) -> mmap.mmap | None:
        held = self._marks.get(relay)
        if held is not None:
            if os.fstat(held[0]).st_nlink:  # still the relay's file: not unlinked on a stop
                return held[1]
            self._forget(relay)
        try:
            fd = os.open(self.run_dir / f"{relay}.pace", os.O_RDONLY)
        except OSError:  # not there (yet, or any more)
            return None
        try:
            view = mmap.mmap(fd, MARK_SIZE, access=mmap.ACCESS_READ)
        except (OSError, ValueError):  # not yet sized: look again next time
            os.close(fd)
            return None
        self._marks[relay] = (fd, view)
        return view

    def _forget(self, relay: str) -> None:
        fd, view = self._marks.pop(relay)
        view.close()
        os.close(fd)

    def locate(self, relay: str, st_num: int) -> tuple[int, int] | None:
        """(smpCnt the status was made on, the simulator's lead in samples), or None when
        either is not known: no simulator paces the fleet, or the mark is not there or has
        moved on past it."""
        board = self._board.read()
        if board is None or not board.running or board.lead < 1:
            return None
        return locate_in(self._mark(relay), st_num, int(board.lead))

    def close(self) -> None:
        for relay in list(self._marks):
            self._forget(relay)
        self._board.close()


class FleetClock:
    """The clock of a relay's communication (retransmissions, TAL, stream loss): monotonic
    seconds that advance no faster than the simulator's model time while a simulator runs,
    so a relay the host did not schedule, or a simulator that waited for one, never makes a
    peer look stale; in real time the two are the same. Without a simulator it is the
    monotonic clock. It never goes backwards and does not jump when a simulator appears."""

    def __init__(self, board: Path, clock: Callable[[], float] = time.monotonic) -> None:
        self._board = _BoardMap(board)
        self._clock = clock
        self._next_look = 0.0
        self._wall = clock()
        self._simulated: float | None = None
        self._value = self._wall

    def _look(self, wall: float) -> None:
        self._board.refresh()
        attached = self._board.view is not None
        self._next_look = wall + (ATTACH_EVERY if attached else LOOK_EVERY)

    def __call__(self) -> float:
        wall = self._clock()
        if wall >= self._next_look:
            self._look(wall)
        words, reals = self._board.words, self._board.reals
        simulated = None
        if words is not None and reals is not None:
            # The simulator's time now: its last sample's model time, running on for at most
            # one sample period; none when it stopped, or has been silent for MAX_HOLD (one
            # that died cannot stop the fleet's clock for ever). Inline: every wake-up.
            for _ in range(1000):  # a writer that died mid-write leaves an odd sequence
                seq = words[0]
                model, sent_at, period = reals[1], reals[2], reals[3]
                if seq & 1 == 0 and words[0] == seq:
                    break
            if period > 0.0 and wall - sent_at <= MAX_HOLD:
                simulated = model + min(max(0.0, wall - sent_at), period)
        step = wall - self._wall
        if simulated is not None and self._simulated is not None:
            step = min(step, simulated - self._simulated)
        if step > 0.0:
            self._value += step
        self._wall, self._simulated = wall, simulated
        return self._value


def fleet_clock(board: Path, clock: Callable[[], float] | None = None) -> Callable[[], float]:
    """A relay's FleetClock on `board`, in C where built (read at every wake-up, it then
    costs no Python frame); `clock` stands for the monotonic clock in tests."""
    if fast is None:
        return FleetClock(board, clock or time.monotonic)
    return fast.fleet_clock(_BoardMap(board), clock, ATTACH_EVERY, LOOK_EVERY, MAX_HOLD)


class RelayMarks:
    """The simulator's view of the paced relays' progress."""

    def __init__(self, run_dir: Path, relays: Iterable[str], *, rate: int, lead: int,
                 first_sample: int = 0) -> None:
        """`first_sample`: the smpCnt the simulator's first sample carries."""
        if lead < 1:
            raise ValueError("the simulator may lead by 1 sample or more")
        self.rate = rate
        self.lead = lead
        self.first_sample = first_sample
        self._run_dir = run_dir
        self._paths: dict[str, Path] = {}
        self._views: dict[str, memoryview] = {}
        self._maps: dict[str, mmap.mmap] = {}
        self._inodes: dict[str, int] = {}  # of the mark file mapped
        self._dropped: dict[str, tuple[int, int] | None] = {}  # -> last look: (inode, mark)
        self.missing: list[str] = []
        for name in relays:
            path = run_dir / f"{name}.pace"
            try:
                view, self._inodes[name] = _map_mark(path)
            except (OSError, ValueError):
                self.missing.append(name)
                continue
            self._maps[name] = view
            self._paths[name] = path
            self._views[name] = memoryview(view).cast("I")
        # what each relay sent before the simulator listened: not waited for
        self._status_before = {name: view[1] for name, view in self._views.items()}
        self._behind: list[str] = []
        self._checked_for = -1

    @property
    def paced(self) -> list[str]:
        return sorted(self._views)

    def laggards(self, sent: int) -> list[str]:
        """The relays that have not yet processed sample `sent - lead`: sample `sent` waits
        for them. Only the previous laggards are read again, so a pass is short."""
        if sent != self._checked_for:
            self._checked_for, self._behind = sent, list(self._views)
        need = sent - self.lead
        self._behind = [name for name in self._behind
                        if processed_index(self._views[name][0], sent, self.rate,
                                           self.first_sample) < need]
        return self._behind

    def unheard(self, heard: Mapping[str, int]) -> list[str]:
        """The paced relays whose last status sent (its stNum) is not yet among what the
        simulator heard (`heard`: relay -> highest stNum received, for every relay whose
        status it subscribes to): a frame still on its way through the kernel, which the
        next sample must not overtake. A status sent before the simulator started listening
        (its marks opened) is not waited for."""
        before = self._status_before
        return [name for name, view in self._views.items()
                if name in heard and view[1] > max(heard[name], before[name])]

    def locate(self, relay: str, st_num: int) -> tuple[int, int] | None:
        """(smpCnt the relay made status `st_num` on, the lead), or None when its mark does
        not hold it (ied.relay.inbox.StatusOrigins, for the simulator's trips)."""
        return locate_in(self._maps.get(relay) if relay in self._views else None, st_num,
                         self.lead)

    def status_sent(self, name: str) -> int:
        """The stNum of the last status the relay says it sent."""
        return self._views[name][1]

    def gone(self) -> list[str]:
        """Paced relays whose mark file was removed (the relay stopped), or replaced by a
        new one (it stopped and was started again before this look): the mark mapped is a
        dead relay's."""
        gone = []
        for name, path in self._paths.items():
            try:
                if os.stat(path).st_ino == self._inodes[name]:
                    continue
            except OSError:
                pass
            gone.append(name)
        return gone

    def drop(self, names: Iterable[str]) -> None:
        """No longer wait for these relays (stopped, or not advancing); `rejoined` takes
        each back once it runs again."""
        for name in names:
            view = self._views.pop(name, None)
            if view is not None:
                view.release()
            if self._paths.pop(name, None) is not None:
                self._dropped[name] = None
        self._behind = [n for n in self._behind if n in self._views]

    @property
    def dropped(self) -> list[str]:
        return sorted(self._dropped)

    def rejoined(self, sent: int) -> list[str]:
        """The dropped relays paced again from sample `sent` on: those whose mark (the
        same file at two looks: a relay started again writes a new one) moved between the
        last look and this one, and stands at sample `sent - lead` or later, so taking them
        back holds no sample. A mark that stands still is no relay running, whatever its
        smpCnt says as the grid's count comes round to it. A relay taken back is waited for
        from the statuses it sends after this look on."""
        back = []
        for name, last in list(self._dropped.items()):
            path = self._run_dir / f"{name}.pace"
            try:
                view, inode = _map_mark(path)
            except (OSError, ValueError):  # not there (yet), or not yet sized by its writer
                self._dropped[name] = None
                continue
            words = memoryview(view).cast("I")
            # the status first: the relay writes it before its sample, so a status sent for
            # a sample read here is not taken for one sent before
            status, mark = words[1], words[0]
            self._dropped[name] = (inode, mark)
            if (last is not None and last[0] == inode and mark not in (0, last[1])
                    and processed_index(mark, sent, self.rate, self.first_sample)
                    >= sent - self.lead):
                old = self._maps.pop(name, None)
                if old is not None:
                    old.close()
                self._maps[name], self._views[name], self._paths[name] = view, words, path
                self._inodes[name] = inode
                self._status_before[name] = status
                del self._dropped[name]
                back.append(name)
            else:
                words.release()
                view.close()
        return back

    def close(self) -> None:
        self.drop(list(self._views))
        for view in self._maps.values():
            view.close()

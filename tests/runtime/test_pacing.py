"""Bounded-lag pacing: the marks the relays leave, the simulator's holds, and the fleet clock
that leaves holds out. Files in a temporary folder; clocks are fakes."""

from __future__ import annotations

import tempfile
from collections.abc import Callable
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from ied._accel import WHY_PYTHON, fast
from ied.runtime.pacing import (
    MARK_SIZE,
    MAX_HOLD,
    ORIGIN_SLOTS,
    FleetClock,
    ModelTimeReader,
    NeighbourMarks,
    ProgressMark,
    RelayMarks,
    SimulatorBoard,
    board_path,
    fleet_clock,
    mark_path,
    model_time,
    note_origin,
    origin_in,
    processed_index,
)


class FakeClock:
    def __init__(self, t: float = 100.0) -> None:
        self.t = t

    def __call__(self) -> float:
        return self.t


ClockMaker = Callable[[Path, FakeClock], Callable[[], float]]
_C_CLOCK = pytest.param(fleet_clock, id="C", marks=pytest.mark.skipif(
    fast is None, reason=f"C against Python: {WHY_PYTHON}"))


@pytest.fixture(params=[pytest.param(FleetClock, id="Python"), _C_CLOCK])
def make_clock(request: pytest.FixtureRequest) -> ClockMaker:
    """The fleet clock as the reference (FleetClock) and as a relay runs it (C, where
    built): every fleet-clock test holds for both."""
    maker: ClockMaker = request.param
    return maker


@given(rate=st.integers(2, 4800), sent=st.integers(1, 10**6), behind=st.integers(0, 10**6))
def test_processed_index_unwraps_the_smp_cnt_of_any_relay_less_than_a_second_behind(
        rate: int, sent: int, behind: int) -> None:
    processed = sent - 1 - behind % rate
    if processed < 0:
        return
    assert processed_index(processed % rate + 1, sent, rate) == processed


def test_processed_index_of_a_relay_that_has_seen_no_sample() -> None:
    assert processed_index(0, 10, 1000) == -1


def test_processed_index_when_the_first_sample_carries_smpcnt_1() -> None:
    """The grid numbers sample i with smpCnt i + 1 (measured one period after time 0)."""
    assert processed_index(1 + 1, 1, 1000, first=1) == 0
    assert processed_index(999 + 1, 1000, 1000, first=1) == 998
    assert processed_index(0 + 1, 1000, 1000, first=1) == 999


def test_relays_behind_are_named_until_their_marks_catch_up(tmp_path: Path) -> None:
    marks_written = {name: ProgressMark(tmp_path / f"{name}.pace") for name in ("R12", "R21")}
    marks = RelayMarks(tmp_path, ["R12", "R21", "R99"], rate=1000, lead=1)
    assert marks.missing == ["R99"]
    assert marks.paced == ["R12", "R21"]
    assert marks.laggards(0) == []                 # sample 0 waits for nobody
    assert marks.laggards(1) == ["R12", "R21"]     # sample 1 waits for sample 0
    marks_written["R12"].write(0)
    assert marks.laggards(1) == ["R21"]
    marks_written["R21"].write(0)
    assert marks.laggards(1) == []
    marks_written["R12"].write(999)                # smpCnt wraps: 999 is sample 999 here
    assert marks.laggards(1000) == ["R21"]
    marks_written["R21"].close()
    assert marks.gone() == ["R21"]
    marks.drop(marks.gone())
    assert marks.laggards(1000) == []
    marks.close()
    marks_written["R12"].close()


def test_a_relay_started_again_is_paced_again_once_its_new_mark_moves_and_catches_up(
        tmp_path: Path) -> None:
    mark = ProgressMark(tmp_path / "R21.pace")
    marks = RelayMarks(tmp_path, ["R21"], rate=1000, lead=1)
    mark.write(9, status_sent=3)
    mark.close()                                   # killed: the runner removes its mark
    marks.drop(marks.gone())
    assert marks.dropped == ["R21"] and marks.paced == []
    assert marks.rejoined(500) == []               # not started again yet
    again = ProgressMark(tmp_path / "R21.pace")    # started again: a new file, no sample
    assert marks.rejoined(500) == []
    again.write(None, status_sent=1)
    assert marks.rejoined(501) == []               # still no sample
    again.write(498)                               # a sample, but two behind 501 - 1
    assert marks.rejoined(501) == []
    again.write(500)
    assert marks.rejoined(501) == ["R21"]
    assert marks.paced == ["R21"] and marks.dropped == []
    assert marks.laggards(502) == ["R21"]          # waited for again
    assert marks.unheard({"R21": 0}) == []         # its status from before: not waited for
    again.write(501, status_sent=2)
    assert marks.laggards(502) == [] and marks.unheard({"R21": 1}) == ["R21"]
    marks.close()
    again.close()


def test_a_mark_replaced_before_the_grid_looked_is_a_relay_gone_then_paced_again(
        tmp_path: Path) -> None:
    """Killed, its mark removed and a new process's written before the grid's look: the
    mark mapped is the dead relay's, which will not move."""
    mark = ProgressMark(tmp_path / "R21.pace")
    marks = RelayMarks(tmp_path, ["R12", "R21"], rate=1000, lead=1)
    mark.write(9)
    assert marks.gone() == []
    mark.close()
    again = ProgressMark(tmp_path / "R21.pace")
    assert marks.gone() == ["R21"]
    marks.drop(marks.gone())
    assert marks.rejoined(11) == []
    again.write(10)
    assert marks.rejoined(11) == ["R21"] and marks.gone() == []
    marks.close()
    again.close()


def test_a_mark_that_stands_still_is_not_paced_again_when_the_count_comes_round_to_it(
        tmp_path: Path) -> None:
    """A relay that hung: its smpCnt wraps into line with the grid's every second."""
    mark = ProgressMark(tmp_path / "R12.pace")
    mark.write(99)
    marks = RelayMarks(tmp_path, ["R12"], rate=1000, lead=1)
    assert marks.laggards(2101) == ["R12"]
    marks.drop(["R12"])                            # not advancing for MAX_HOLD
    assert marks.rejoined(3099) == []
    assert marks.rejoined(3100) == []              # sample 3099 carries smpCnt 99: "caught up"
    mark.write(100)                                # it runs again
    assert marks.rejoined(3101) == ["R12"]
    marks.close()
    mark.close()


def test_a_larger_lead_lets_the_simulator_run_ahead(tmp_path: Path) -> None:
    mark = ProgressMark(tmp_path / "R12.pace")
    marks = RelayMarks(tmp_path, ["R12"], rate=1000, lead=3)
    assert marks.laggards(2) == []                 # samples 0-2 wait for nobody
    assert marks.laggards(3) == ["R12"]            # sample 3 waits for sample 0
    mark.write(1)
    assert marks.laggards(4) == []
    marks.close()
    mark.close()


def test_the_fleet_clock_runs_no_faster_than_the_simulators_model_time(
        tmp_path: Path, make_clock: ClockMaker) -> None:
    wall = FakeClock()
    board = SimulatorBoard(board_path(tmp_path), period=0.001)
    clock = make_clock(board_path(tmp_path), wall)
    start = clock()
    board.tick(0.000, wall.t)
    wall.t += 0.0005
    assert clock() == pytest.approx(start + 0.0005)   # in real time: the wall clock
    wall.t += 0.2                                     # the simulator sends nothing
    assert clock() == pytest.approx(start + 0.001)    # one sample period past the last
    board.tick(0.001, wall.t)
    wall.t += 0.0001
    assert clock() == pytest.approx(start + 0.0011)
    board.tick(0.002, wall.t)                         # a simulator catching up in a burst:
    wall.t += 0.00001                                 # never faster than the wall either
    assert clock() == pytest.approx(start + 0.00111)
    board.close()
    wall.t += 1.0                                     # stopped: the wall clock again
    assert clock() == pytest.approx(start + 1.00111)


def test_a_simulator_silent_for_max_hold_no_longer_stops_the_clock(
        tmp_path: Path, make_clock: ClockMaker) -> None:
    wall = FakeClock()
    board = SimulatorBoard(board_path(tmp_path), period=0.001)
    board.tick(5.0, wall.t)                           # and then it dies
    clock = make_clock(board_path(tmp_path), wall)
    start = clock()
    wall.t += MAX_HOLD / 2
    assert clock() == pytest.approx(start + 0.001)
    wall.t += MAX_HOLD
    first = clock()
    wall.t += 3.0
    assert clock() == pytest.approx(first + 3.0)


def test_the_fleet_clock_does_not_jump_when_it_finds_a_running_simulator(
        tmp_path: Path, make_clock: ClockMaker) -> None:
    wall = FakeClock()
    clock = make_clock(board_path(tmp_path), wall)
    start = clock()
    board = SimulatorBoard(board_path(tmp_path), period=0.001)
    board.tick(42.0, wall.t)                          # model time far from the wall's
    wall.t += 0.0004
    assert clock() == pytest.approx(start + 0.0004)
    board.close()


def test_without_a_board_the_fleet_clock_is_the_wall_clock(
        tmp_path: Path, make_clock: ClockMaker) -> None:
    wall = FakeClock()
    clock = make_clock(board_path(tmp_path), wall)
    start = clock()
    wall.t += 2.0
    assert clock() - start == pytest.approx(2.0)


# what happens between two readings of the clock: the wall moves on (seconds); the
# simulator ticks at a model time; it stops (its board goes); a new one starts
_CLOCK_STEP = st.one_of(
    st.tuples(st.just("wall"), st.floats(0.0, 3.0)),
    st.tuples(st.just("tick"), st.floats(0.0, 100.0)),
    st.tuples(st.just("stop"), st.none()),
    st.tuples(st.just("start"), st.floats(0.0001, 0.01)))


@pytest.mark.skipif(fast is None, reason=f"C against Python: {WHY_PYTHON}")
@given(steps=st.lists(_CLOCK_STEP, max_size=40))
def test_the_c_fleet_clock_reads_what_the_reference_reads(
        steps: list[tuple[str, float | None]]) -> None:
    with tempfile.TemporaryDirectory() as folder:
        path, wall = board_path(Path(folder)), FakeClock()
        board: SimulatorBoard | None = SimulatorBoard(path, period=0.001)
        ours, theirs = fleet_clock(path, wall), FleetClock(path, wall)
        for kind, value in steps:
            if kind == "wall":
                wall.t += value or 0.0
            elif kind == "tick" and board is not None:
                board.tick(value or 0.0, wall.t)
            elif kind == "stop" and board is not None:
                board.close()
                board = None
            elif kind == "start" and board is None:
                board = SimulatorBoard(path, period=value or 0.001)
            assert ours() == theirs()
        if board is not None:
            board.close()


def test_a_mark_sits_beside_the_status_socket(tmp_path: Path) -> None:
    assert mark_path(tmp_path / "R12.sock") == tmp_path / "R12.pace"


def test_a_watcher_reads_the_model_time_only_while_a_simulator_runs(tmp_path: Path) -> None:
    """What the fleet runner times a `--kill` by: nothing before the board exists, nothing
    before its first tick or after it stopped."""
    path = board_path(tmp_path)
    assert model_time(path) is None
    board = SimulatorBoard(path, period=0.001)
    assert model_time(path) is None                   # created, no sample yet
    board.tick(2.151, 100.0)
    assert model_time(path) == 2.151
    board.close()
    assert model_time(path) is None


def test_a_reader_that_asks_often_follows_a_new_simulator_board(tmp_path: Path) -> None:
    """The fleet runner's reader maps the board once: it still sees the simulator stop, and
    a new simulator's board (a new file) after it."""
    path = board_path(tmp_path)
    reader = ModelTimeReader(path)
    assert reader() is None
    first = SimulatorBoard(path, period=0.001)
    first.tick(1.5, 100.0)
    assert reader() == 1.5
    first.tick(1.75, 100.25)
    assert reader() == 1.75
    first.close()
    assert reader() is None
    second = SimulatorBoard(path, period=0.001)
    second.tick(0.25, 200.0)
    assert reader() == 0.25
    second.close()
    reader.close()


def test_a_status_sent_is_unheard_until_the_simulator_has_its_stnum(tmp_path: Path) -> None:
    mark = ProgressMark(tmp_path / "R12.pace")
    mark.write(None, status_sent=2)                # sent before the simulator listened
    marks = RelayMarks(tmp_path, ["R12"], rate=1000, lead=1)
    assert marks.unheard({"R12": 0}) == []         # not waited for
    mark.write(5, status_sent=3)
    assert marks.unheard({"R12": 0}) == ["R12"] and marks.unheard({"R12": 2}) == ["R12"]
    assert marks.unheard({"R12": 3}) == [] and marks.status_sent("R12") == 3
    assert marks.unheard({}) == []                 # a status the simulator does not hear
    marks.close()
    mark.close()


@given(st_num=st.integers(1, 2**32 - 1), smp_cnt=st.integers(0, 4799))
def test_a_mark_keeps_the_sample_a_status_was_made_on(st_num: int, smp_cnt: int) -> None:
    mark = bytearray(MARK_SIZE)
    note_origin(mark, st_num, smp_cnt)
    assert origin_in(mark, st_num) == smp_cnt
    assert origin_in(mark, st_num + ORIGIN_SLOTS) is None   # the same slot, another status
    assert origin_in(mark, st_num + 1) is None               # never noted


def test_a_neighbour_locates_a_status_in_its_peer_s_file_and_the_board_s_lead(
        tmp_path: Path) -> None:
    neighbours = NeighbourMarks(tmp_path, board_path(tmp_path))
    mark = ProgressMark(tmp_path / "R21.pace")
    note_origin(mark.buffer, 7, 123)
    assert neighbours.locate("R21", 7) is None                # no simulator: no lead
    board = SimulatorBoard(board_path(tmp_path), period=1 / 4800, lead=4)
    board.tick(0.0, 100.0)
    assert neighbours.locate("R21", 7) == (123, 4)
    assert neighbours.locate("R21", 8) is None and neighbours.locate("R99", 7) is None
    mark.close()
    again = ProgressMark(tmp_path / "R21.pace")               # R21 started anew: a new file
    assert neighbours.locate("R21", 7) is None
    note_origin(again.buffer, 7, 5)
    assert neighbours.locate("R21", 7) == (5, 4)
    board.close()
    assert neighbours.locate("R21", 7) is None                # the simulator stopped
    again.close()
    neighbours.close()

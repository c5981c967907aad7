from collections import Counter

from ied.fleet.run import Reading


def reading(wall: float, pids: dict[str, int], cpu: dict[str, float],
            frames: dict[str, int], goose: dict[str, dict[str, int]]) -> Reading:
    return Reading(wall, (0, 0), pids, cpu, frames,
                   {name: Counter(events) for name, events in goose.items()})


START = reading(1.0, {"A": 10, "B": 20}, {"A": 1.0, "B": 2.0}, {"A": 100, "B": 500},
                {"A": {"accepted:fresh": 100}, "B": {"accepted:fresh": 500, "stale": 3}})


def test_a_relay_that_kept_running_counts_the_difference() -> None:
    end = reading(3.0, {"A": 10, "B": 20}, {"A": 1.5, "B": 2.25}, {"A": 130, "B": 540},
                  {"A": {"accepted:fresh": 130}, "B": {"accepted:fresh": 540, "stale": 3}})
    usage = end.since(START)
    assert usage.wall_s == 2.0
    assert usage.cpu_s == {"A": 0.5, "B": 0.25}
    assert usage.frames == {"A": 30, "B": 40}
    assert end.goose_events_since(START) == {"accepted:fresh": 70}


def test_a_restarted_relay_counts_from_its_new_start() -> None:
    # B died and was started again: its counters began at zero, below the old ones
    end = reading(3.0, {"A": 10, "B": 21}, {"A": 1.5, "B": 0.25}, {"A": 130, "B": 40},
                  {"A": {"accepted:fresh": 130}, "B": {"accepted:fresh": 40, "stale": 1}})
    usage = end.since(START)
    assert usage.cpu_s == {"A": 0.5}
    assert usage.frames == {"A": 30, "B": 40}
    assert end.goose_events_since(START) == {"accepted:fresh": 70, "stale": 1}

from __future__ import annotations

from typing import Any

import pytest
import yaml
from hypothesis import given
from hypothesis import strategies as st

from ied.scl.errors import ConfigError
from ied.scl.topology import topology

from .conftest import REPO


def test_r12_neighbours_are_the_papers(microgrid_config: dict[str, Any]) -> None:
    paper = yaml.safe_load((REPO / "configs" / "paper_tables.yaml").read_text())
    want = paper["relay_rules"]["R12_neighbours"]
    topo = topology(microgrid_config)
    got: dict[str, list[str]] = {}
    for n in topo.neighbours(topo.relay("R12")):
        got.setdefault(n.role, []).append(n.relay.name)
    assert got == {"opposite_adjacent": [want["opposite_adjacent"]],
                   "downstream_same": want["downstream_same_direction"],
                   "downstream_opposite": want["downstream_opposite_direction"]}


edges = st.sets(st.tuples(st.integers(1, 8), st.integers(1, 8)).filter(lambda e: e[0] < e[1]),
                min_size=1, max_size=14)


@given(edges)
def test_roles_follow_from_the_topology(lines: set[tuple[int, int]]) -> None:
    config = {"buses": {f"B{n}": {} for n in range(1, 9)},
              "lines": {f"L{a}_{b}": {"from": f"B{a}", "to": f"B{b}"} for a, b in sorted(lines)}}
    topo = topology(config)
    assert len(topo.relays) == 2 * len(lines)
    assert [r.index for r in topo.relays] == list(range(1, len(topo.relays) + 1))
    for relay in topo.relays:
        assert relay.name == f"R{relay.bus[1:]}{relay.remote_bus[1:]}"
        neighbours = topo.neighbours(relay)
        opposite = [n.relay for n in neighbours if n.role == "opposite_adjacent"]
        same = [n.relay for n in neighbours if n.role == "downstream_same"]
        far = [n.relay for n in neighbours if n.role == "downstream_opposite"]
        assert opposite == [topo.opposite(relay)] and topo.opposite(opposite[0]) == relay
        degree = sum(relay.remote_bus in (f"B{a}", f"B{b}") for a, b in lines)
        assert len(same) == len(far) == degree - 1
        for s, f in zip(same, far, strict=True):
            assert s.bus == relay.remote_bus and s.line != relay.line
            assert f == topo.opposite(s) and f.remote_bus == relay.remote_bus


def test_sources_must_sit_on_a_bus() -> None:
    with pytest.raises(ConfigError, match=r"sources\.S1 names unknown bus 'B9'"):
        topology({"buses": {"B1": {}, "B2": {}}, "lines": {"L12": {"from": "B1", "to": "B2"}},
                  "sources": {"S1": {"bus": "B9"}}})
